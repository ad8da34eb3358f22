#pragma once

#include <cstddef>
#include <string>

namespace scorpion::server::auth {

// Passwords as libsodium's Argon2id strings (salt and parameters inside the string, so a hash
// made with other costs still verifies). The default costs make one hash take about 0.1 s on
// the 2-core Debian 12 reference machine (tests/bench/server/auth/password_hash_cost), slow
// enough to make guessing expensive, fast enough for a login.
class PasswordHasher {
 public:
  struct Cost {
    unsigned long long ops = 2;                // Argon2 passes
    std::size_t mem_bytes = 32 * 1024 * 1024;  // memory per hash
  };
  // The cheapest costs libsodium allows: for unit tests only, never for accounts on a vehicle.
  static Cost minimal_cost();

  PasswordHasher();  // the default costs
  explicit PasswordHasher(Cost cost);

  // Throws std::runtime_error when libsodium is out of memory (the only way it fails).
  [[nodiscard]] std::string hash(const std::string& password) const;
  // False for a wrong password and for a malformed hash alike.
  [[nodiscard]] static bool verify(const std::string& hash, const std::string& password);

 private:
  Cost cost_;
};

}  // namespace scorpion::server::auth
