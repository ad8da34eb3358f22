#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "proto/FieldReader.hpp"
#include "proto/ServerMessages.hpp"

namespace scorpion::server {

// Who may command the vehicle. One holder at a time: a WebSocket session (for as long as its
// socket is open) or a REST client with a token (until it has sent no command for the lease
// timeout, pilot.lease_timeout_s; stale input only makes the thrusters neutral). Pure logic;
// the caller passes the times in and tells the control loop when the holder changes.
class PilotLease {
 public:
  explicit PilotLease(std::int64_t rest_timeout_ns) : rest_timeout_ns_(rest_timeout_ns) {}
  void set_rest_timeout_ns(std::int64_t ns) { rest_timeout_ns_ = ns; }

  // On success returns nothing; otherwise pilot_taken naming the holder.
  std::optional<proto::FieldError> acquire_ws(std::uint64_t session, const std::string& name,
                                              std::int64_t now_ns, std::int64_t now_utc_us);
  // token: a logged-in session's token to hold the lease with, or empty for a new one (filled
  // in on success). The same token taking it again keeps the lease.
  std::optional<proto::FieldError> acquire_rest(const std::string& name, std::int64_t now_ns,
                                                std::int64_t now_utc_us, std::string& token);
  // True if this session held the lease (it no longer does).
  bool release_ws(std::uint64_t session);
  bool release_rest(const std::string& token);
  // Checks a REST command's token; on success nothing.
  std::optional<proto::FieldError> check_token(const std::string& token) const;
  [[nodiscard]] bool held_by_session(std::uint64_t session) const;
  void input_received(std::int64_t now_ns);
  // True (and the lease is dropped) when a REST holder's input went stale.
  bool expire_rest(std::int64_t now_ns);
  // A hand-over: the lease goes to this session (or REST token) whoever held it; returns the
  // session that held it before (0: a REST holder or nobody).
  std::uint64_t hand_to_ws(std::uint64_t session, const std::string& name, std::int64_t now_ns,
                           std::int64_t now_utc_us);
  std::uint64_t hand_to_rest(const std::string& token, const std::string& name, std::int64_t now_ns,
                             std::int64_t now_utc_us);
  // How long the holder has sent no input or command (0 when nobody holds the lease).
  [[nodiscard]] std::int64_t idle_ns(std::int64_t now_ns) const;
  [[nodiscard]] std::int64_t timeout_ns() const { return rest_timeout_ns_; }
  // A fresh random token (32 hex digits).
  static std::string new_token();

  [[nodiscard]] proto::PilotInfo info() const;
  [[nodiscard]] bool held() const { return holder_.has_value(); }

 private:
  struct Holder {
    std::uint64_t session = 0;  // 0 for a REST holder
    std::string token;
    std::string name;
    std::int64_t since_utc_us = 0;
    std::int64_t last_activity_ns = 0;
  };
  [[nodiscard]] proto::FieldError taken() const;

  std::int64_t rest_timeout_ns_;
  std::optional<Holder> holder_;
};

}  // namespace scorpion::server
