#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "server/auth/Role.hpp"
#include "vehicle/core/Clock.hpp"

namespace scorpion::server::auth {

struct Session {
  std::string token;  // 64 hex digits from libsodium's randombytes
  std::string name;   // the account
  Role role = Role::kObserver;
  std::int64_t expires_mono_ns = 0;
  std::int64_t expires_utc_us = 0;
};

// The logged-in sessions, in memory (a restart logs everyone out). Time comes from the clock,
// so expiry is tested on a ManualClock.
class SessionTokens {
 public:
  SessionTokens(const vehicle::core::Clock& clock, double ttl_s, std::size_t max_sessions = 256);

  // A new session; the oldest one goes when max_sessions are open.
  Session issue(const std::string& name, Role role);
  // The session of a token that is known and not expired (expired ones are forgotten here).
  [[nodiscard]] std::optional<Session> find(const std::string& token);
  // True if the token was open.
  bool revoke(const std::string& token);
  // Every session of an account (the account was removed); returns how many.
  std::size_t revoke_account(const std::string& name);
  [[nodiscard]] std::size_t size() const { return sessions_.size(); }

 private:
  const vehicle::core::Clock& clock_;
  std::int64_t ttl_ns_;
  std::size_t max_sessions_;
  std::vector<Session> sessions_;  // oldest first; a few dozen at most
};

}  // namespace scorpion::server::auth
