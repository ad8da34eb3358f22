#include "server/auth/AccountStore.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace scorpion::server::auth {

using nlohmann::json;

AccountStore::AccountStore(std::string path) : path_(std::move(path)) {}

std::string AccountStore::check_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return "an account name has 1 to 64 characters";
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-' || c == '@';
    if (!ok) return "an account name may hold only letters, digits, '.', '_', '-' and '@'";
  }
  return {};
}

void AccountStore::load() {
  accounts_.clear();
  std::ifstream in(path_);
  if (!in) {
    if (!std::filesystem::exists(path_)) return;  // the first run: no accounts yet
    throw std::runtime_error("accounts file '" + path_ +
                             "' cannot be read: check its owner and permissions (0600)");
  }
  const json j = json::parse(in, nullptr, false);
  auto bad = [&](const std::string& why) {
    return std::runtime_error("accounts file '" + path_ + "': " + why +
                              "; fix it or remove it and create the accounts again with "
                              "'scorpion user add'");
  };
  if (j.is_discarded() || !j.is_object() || !j.contains("accounts") || !j["accounts"].is_array()) {
    throw bad("not a JSON object with an array 'accounts'");
  }
  for (const auto& a : j["accounts"]) {
    if (!a.is_object() || !a.value("name", json()).is_string() ||
        !a.value("role", json()).is_string() || !a.value("password_hash", json()).is_string()) {
      throw bad("every account needs the strings 'name', 'role' and 'password_hash'");
    }
    Account acc{a["name"].get<std::string>(), Role::kObserver,
                a["password_hash"].get<std::string>()};
    const auto role = role_from_string(a["role"].get<std::string>());
    if (!role) throw bad("account '" + acc.name + "' has an unknown role");
    acc.role = *role;
    if (auto why = check_name(acc.name); !why.empty()) throw bad("'" + acc.name + "': " + why);
    accounts_.push_back(std::move(acc));
  }
}

std::optional<Account> AccountStore::find(const std::string& name) const {
  for (const auto& a : accounts_) {
    if (a.name == name) return a;
  }
  return std::nullopt;
}

std::string AccountStore::add(const Account& a) {
  if (auto why = check_name(a.name); !why.empty()) return "name: " + why;
  if (a.password_hash.empty()) return "password: an account needs a password";
  if (find(a.name)) return "name: an account '" + a.name + "' exists; remove it first";
  accounts_.push_back(a);
  if (auto why = save(); !why.empty()) {
    accounts_.pop_back();
    return why;
  }
  return {};
}

std::string AccountStore::remove(const std::string& name) {
  const auto before = accounts_;
  std::erase_if(accounts_, [&](const Account& a) { return a.name == name; });
  if (accounts_.size() == before.size()) return "name: no account '" + name + "'";
  if (auto why = save(); !why.empty()) {
    accounts_ = before;
    return why;
  }
  return {};
}

std::string AccountStore::save() const {
  json list = json::array();
  for (const auto& a : accounts_) {
    list.push_back({{"name", a.name},
                    {"role", std::string(to_string(a.role))},
                    {"password_hash", a.password_hash}});
  }
  const std::string text = json{{"accounts", list}}.dump(2) + "\n";
  const std::filesystem::path target(path_);
  if (target.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(target.parent_path(), ec);
  }
  const std::string tmp = path_ + ".tmp";
  auto failed = [&](const char* what) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return "accounts file '" + path_ + "' could not be " + what + " (" + why +
           "): check that its folder is writable";
  };
  // Created 0600 from the start: the hashes are never readable by others, not even briefly.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return failed("written");
  ::fchmod(fd, 0600);  // an older temporary file may have had other bits
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0) {
      ::close(fd);
      return failed("written");
    }
    off += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    return failed("synced");
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path_.c_str()) != 0) return failed("replaced");
  return {};
}

}  // namespace scorpion::server::auth
