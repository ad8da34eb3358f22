#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "server/Net.hpp"
#include "server/PilotRequests.hpp"

namespace scorpion::server {

class VehicleGateway;
class WsHub;

// The explicit hand-over of the pilot's seat (network thread): a console or script asks, the
// pilot grants or denies; a request is granted at once when nobody holds the lease, and the
// oldest one when the pilot released it, was lost or has been silent past the lease timeout.
// Every change goes to every /ws client as `pilot_lease` (holder and who asked); a requester
// is told the outcome as `pilot_answer`. Each grant is a pilot change for the control loop
// (thrusters neutral, the new pilot's input needed before it drives) and an info alert.
class PilotHandover {
 public:
  PilotHandover(net::io_context& ioc, VehicleGateway& gateway, WsHub& hub,
                double request_timeout_s);

  void start();
  void stop();

  struct Asked {
    std::optional<proto::FieldError> error;
    PilotRequest request;
    bool granted = false;  // nobody held the lease: it is the requester's now
  };
  // A request from a /ws session (token empty) or a REST client (session 0, the token it will
  // hold the lease with).
  Asked request(std::uint64_t session, const std::string& token, const std::string& name);
  // The pilot's answer; the caller has checked that `by` holds the lease. Unknown or no
  // longer pending ids are refused (not_found, naming the pending ones).
  std::optional<proto::FieldError> answer(std::uint64_t id, bool grant, const std::string& by);
  // A /ws session's socket closed: its request (if any) is cancelled.
  void session_closed(std::uint64_t session);

  // Holder, pending requests and the timeouts (GET /api/v1/pilot; `pilot_lease` adds type).
  [[nodiscard]] nlohmann::json lease_json() const;
  [[nodiscard]] nlohmann::json lease_message() const;
  // {"id", "state", "message"} of a request, or nothing for an unknown id.
  [[nodiscard]] std::optional<nlohmann::json> request_json(std::uint64_t id) const;
  void broadcast();
  [[nodiscard]] const PilotRequests& requests() const { return requests_; }

 private:
  void tick();
  // Moves the lease to a pending request's sender and tells everyone.
  void grant(std::uint64_t id, const std::string& why);
  void tell(const PilotRequest& r, RequestOutcome outcome, const std::string& message);

  VehicleGateway& gateway_;
  WsHub& hub_;
  net::steady_timer timer_;
  PilotRequests requests_;
  bool stopped_ = false;
};

}  // namespace scorpion::server
