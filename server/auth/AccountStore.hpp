#pragma once

#include <optional>
#include <string>
#include <vector>

#include "server/auth/Role.hpp"

namespace scorpion::server::auth {

struct Account {
  std::string name;
  Role role = Role::kObserver;
  std::string password_hash;  // PasswordHasher's Argon2id string
};

// The vehicle's accounts, in a JSON file ({"accounts": [{"name","role","password_hash"}]})
// readable by its owner only (0600). Every change is written to a temporary file, synced and
// renamed over the old one, so a power cut leaves the old file or the new one, never half.
class AccountStore {
 public:
  explicit AccountStore(std::string path);

  // Reads the file; a missing file is no accounts (the first run). Throws std::runtime_error
  // naming the file and what is wrong with it.
  void load();
  // Each returns "" or why not (which field, why); a change is saved before it returns.
  std::string add(const Account& a);
  std::string remove(const std::string& name);
  [[nodiscard]] std::optional<Account> find(const std::string& name) const;
  [[nodiscard]] const std::vector<Account>& accounts() const { return accounts_; }
  [[nodiscard]] bool empty() const { return accounts_.empty(); }
  [[nodiscard]] const std::string& path() const { return path_; }

  // Why a name is not allowed, or "": 1-64 of letters, digits, '.', '_', '-', '@'.
  static std::string check_name(const std::string& name);

 private:
  std::string save() const;

  std::string path_;
  std::vector<Account> accounts_;
};

}  // namespace scorpion::server::auth
