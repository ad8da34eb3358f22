#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "proto/FieldReader.hpp"

namespace scorpion::server {

// One console's or script's request to take the pilot's seat.
struct PilotRequest {
  std::uint64_t id = 0;
  std::uint64_t session = 0;  // the /ws session that asked; 0 for a REST client
  std::string token;          // a REST requester's token: the lease's once granted
  std::string name;
  std::int64_t t_utc_us = 0;  // when it asked
  std::int64_t expires_ns = 0;
  std::int64_t expires_utc_us = 0;
};

// What became of a request that is no longer pending.
enum class RequestOutcome { kPending, kGranted, kDenied, kExpired, kCancelled };
const char* to_string(RequestOutcome o);

// The requests waiting for the pilot's answer, oldest first: at most one per session (or REST
// token), each expiring after the request timeout, at most kMaxPending in all; the outcomes of
// the last kHistory answered ones are kept so a script can ask what became of its request.
// Pure logic on times passed in; PilotHandover acts on what it returns.
class PilotRequests {
 public:
  static constexpr std::size_t kMaxPending = 16;
  static constexpr std::size_t kHistory = 64;

  explicit PilotRequests(std::int64_t timeout_ns) : timeout_ns_(timeout_ns) {}

  // Records a request, or renews the one this session (or token) already has; nothing on
  // success (out holds it), else why not (too many waiting).
  std::optional<proto::FieldError> add(std::uint64_t session, const std::string& token,
                                       const std::string& name, std::int64_t now_ns,
                                       std::int64_t now_utc_us, PilotRequest& out);
  // Removes a pending request and records how it ended; nothing if it is not pending.
  std::optional<PilotRequest> close(std::uint64_t id, RequestOutcome outcome,
                                    const std::string& message);
  // Closes (cancelled) the request of a session whose socket closed, if any.
  std::optional<PilotRequest> cancel_session(std::uint64_t session, const std::string& message);
  // Closes (expired) every request past its time, oldest first.
  std::vector<PilotRequest> expire(std::int64_t now_ns);

  [[nodiscard]] const PilotRequest* find(std::uint64_t id) const;
  [[nodiscard]] const std::deque<PilotRequest>& pending() const { return pending_; }
  [[nodiscard]] bool empty() const { return pending_.empty(); }
  // kPending, an outcome with its message, or nothing for an id never issued (or forgotten).
  [[nodiscard]] std::optional<std::pair<RequestOutcome, std::string>> outcome(
      std::uint64_t id) const;
  [[nodiscard]] std::int64_t timeout_ns() const { return timeout_ns_; }

 private:
  struct Answered {
    std::uint64_t id;
    RequestOutcome outcome;
    std::string message;
  };
  std::int64_t timeout_ns_;
  std::uint64_t next_id_ = 1;
  std::deque<PilotRequest> pending_;
  std::deque<Answered> history_;
};

}  // namespace scorpion::server
