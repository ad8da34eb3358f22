#include "server/auth/SessionTokens.hpp"

#include <sodium.h>

#include <algorithm>
#include <stdexcept>

namespace scorpion::server::auth {

SessionTokens::SessionTokens(const vehicle::core::Clock& clock, double ttl_s,
                             std::size_t max_sessions)
    : clock_(clock),
      ttl_ns_(static_cast<std::int64_t>(ttl_s * 1e9)),
      max_sessions_(std::max<std::size_t>(1, max_sessions)) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium cannot be initialised");
}

Session SessionTokens::issue(const std::string& name, Role role) {
  unsigned char raw[32];
  randombytes_buf(raw, sizeof raw);
  char hex[2 * sizeof raw + 1];
  sodium_bin2hex(hex, sizeof hex, raw, sizeof raw);
  const auto now = clock_.now_mono_ns();
  Session s{hex, name, role, now + ttl_ns_, clock_.now_utc_us() + ttl_ns_ / 1000};
  std::erase_if(sessions_, [now](const Session& o) { return o.expires_mono_ns <= now; });
  if (sessions_.size() >= max_sessions_) sessions_.erase(sessions_.begin());
  sessions_.push_back(s);
  return s;
}

std::optional<Session> SessionTokens::find(const std::string& token) {
  if (token.empty()) return std::nullopt;
  const auto now = clock_.now_mono_ns();
  for (auto it = sessions_.begin(); it != sessions_.end(); ++it) {
    // Constant time: how much of a guessed token matched is not told by the time taken.
    if (it->token.size() == token.size() &&
        sodium_memcmp(it->token.data(), token.data(), token.size()) == 0) {
      if (it->expires_mono_ns <= now) {
        sessions_.erase(it);
        return std::nullopt;
      }
      return *it;
    }
  }
  return std::nullopt;
}

bool SessionTokens::revoke(const std::string& token) {
  return std::erase_if(sessions_, [&](const Session& s) { return s.token == token; }) > 0;
}

std::size_t SessionTokens::revoke_account(const std::string& name) {
  return std::erase_if(sessions_, [&](const Session& s) { return s.name == name; });
}

}  // namespace scorpion::server::auth
