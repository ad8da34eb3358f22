#include "server/PilotLease.hpp"

#include <cstdio>
#include <random>

namespace scorpion::server {

proto::FieldError PilotLease::taken() const {
  const std::string via = holder_->session != 0 ? "the console (WebSocket)" : "a REST client";
  return {"pilot_taken",
          "the pilot lease is held by '" + holder_->name + "' via " + via +
              "; wait until it is released or ask them to release it",
          "role"};
}

std::string PilotLease::new_token() {
  static std::random_device rd;
  std::uniform_int_distribution<unsigned> d(0, 255);
  std::string t;
  char b[3];
  for (int i = 0; i < 16; ++i) {
    std::snprintf(b, sizeof b, "%02x", d(rd));
    t += b;
  }
  return t;
}

std::optional<proto::FieldError> PilotLease::acquire_ws(std::uint64_t session,
                                                        const std::string& name,
                                                        std::int64_t now_ns,
                                                        std::int64_t now_utc_us) {
  if (holder_ && holder_->session == session) return std::nullopt;
  if (holder_) return taken();
  holder_ = Holder{session, {}, name, now_utc_us, now_ns};
  return std::nullopt;
}

std::optional<proto::FieldError> PilotLease::acquire_rest(const std::string& name,
                                                          std::int64_t now_ns,
                                                          std::int64_t now_utc_us,
                                                          std::string& token) {
  if (holder_ && holder_->session == 0 && !token.empty() && holder_->token == token) {
    holder_->last_activity_ns = now_ns;
    return std::nullopt;
  }
  if (holder_) return taken();
  if (token.empty()) token = new_token();
  holder_ = Holder{0, token, name, now_utc_us, now_ns};
  return std::nullopt;
}

bool PilotLease::release_ws(std::uint64_t session) {
  if (!holder_ || holder_->session != session) return false;
  holder_.reset();
  return true;
}

bool PilotLease::release_rest(const std::string& token) {
  if (!holder_ || holder_->session != 0 || holder_->token != token) return false;
  holder_.reset();
  return true;
}

std::optional<proto::FieldError> PilotLease::check_token(const std::string& token) const {
  if (holder_ && holder_->session == 0 && !token.empty() && holder_->token == token) {
    return std::nullopt;
  }
  if (holder_) return taken();
  return proto::FieldError{"bad_token",
                           token.empty()
                               ? "this command needs the pilot lease: POST /api/v1/pilot, "
                                 "then send 'Authorization: Bearer <token>'"
                               : "the token is not (or no longer) valid: the lease expired "
                                 "or was released; take it again with POST /api/v1/pilot",
                           "Authorization"};
}

bool PilotLease::held_by_session(std::uint64_t session) const {
  return holder_ && holder_->session == session && session != 0;
}

void PilotLease::input_received(std::int64_t now_ns) {
  if (holder_) holder_->last_activity_ns = now_ns;
}

bool PilotLease::expire_rest(std::int64_t now_ns) {
  if (holder_ && holder_->session == 0 && now_ns - holder_->last_activity_ns > rest_timeout_ns_) {
    holder_.reset();
    return true;
  }
  return false;
}

std::uint64_t PilotLease::hand_to_ws(std::uint64_t session, const std::string& name,
                                     std::int64_t now_ns, std::int64_t now_utc_us) {
  const std::uint64_t before = holder_ ? holder_->session : 0;
  holder_ = Holder{session, {}, name, now_utc_us, now_ns};
  return before;
}

std::uint64_t PilotLease::hand_to_rest(const std::string& token, const std::string& name,
                                       std::int64_t now_ns, std::int64_t now_utc_us) {
  const std::uint64_t before = holder_ ? holder_->session : 0;
  holder_ = Holder{0, token, name, now_utc_us, now_ns};
  return before;
}

std::int64_t PilotLease::idle_ns(std::int64_t now_ns) const {
  return holder_ ? now_ns - holder_->last_activity_ns : 0;
}

proto::PilotInfo PilotLease::info() const {
  if (!holder_) return {};
  return {true, holder_->name, holder_->session != 0 ? "ws" : "rest", holder_->since_utc_us,
          holder_->session};
}

}  // namespace scorpion::server
