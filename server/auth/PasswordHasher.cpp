#include "server/auth/PasswordHasher.hpp"

#include <sodium.h>

#include <stdexcept>

namespace scorpion::server::auth {

namespace {
void init_sodium() {
  // Idempotent and thread-safe; picks the fastest implementations for this CPU.
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
}
}  // namespace

PasswordHasher::Cost PasswordHasher::minimal_cost() {
  return {crypto_pwhash_OPSLIMIT_MIN, crypto_pwhash_MEMLIMIT_MIN};
}

PasswordHasher::PasswordHasher() : PasswordHasher(Cost{}) {}

PasswordHasher::PasswordHasher(Cost cost) : cost_(cost) {
  init_sodium();
}

std::string PasswordHasher::hash(const std::string& password) const {
  char out[crypto_pwhash_STRBYTES];
  if (crypto_pwhash_str_alg(out, password.data(), password.size(), cost_.ops, cost_.mem_bytes,
                            crypto_pwhash_ALG_ARGON2ID13) != 0) {
    throw std::runtime_error("hashing a password ran out of memory (" +
                             std::to_string(cost_.mem_bytes >> 20) +
                             " MiB needed); free memory or lower the cost");
  }
  return out;
}

bool PasswordHasher::verify(const std::string& hash, const std::string& password) {
  init_sodium();
  if (hash.empty() || hash.size() >= crypto_pwhash_STRBYTES) return false;
  return crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
}

}  // namespace scorpion::server::auth
