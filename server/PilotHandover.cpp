#include "server/PilotHandover.hpp"

#include <vector>

#include "proto/ServerMessages.hpp"
#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"

namespace scorpion::server {

using nlohmann::json;

namespace {

constexpr auto kTick = std::chrono::milliseconds(100);

std::string seconds(std::int64_t ns) {
  return std::to_string((ns + 500'000'000) / 1'000'000'000) + " s";
}

}  // namespace

PilotHandover::PilotHandover(net::io_context& ioc, VehicleGateway& gateway, WsHub& hub,
                             double request_timeout_s)
    : gateway_(gateway),
      hub_(hub),
      timer_(ioc),
      requests_(static_cast<std::int64_t>(request_timeout_s * 1e9)) {}

void PilotHandover::start() {
  tick();
}

void PilotHandover::stop() {
  stopped_ = true;
  timer_.cancel();
}

PilotHandover::Asked PilotHandover::request(std::uint64_t session, const std::string& token,
                                            const std::string& name) {
  Asked out;
  auto& lease = gateway_.lease();
  const bool holds =
      session != 0 ? lease.held_by_session(session) : (!token.empty() && !lease.check_token(token));
  if (holds) {
    out.error = proto::FieldError{"already_pilot", "you hold the pilot lease already", "type"};
    return out;
  }
  const auto& clock = gateway_.clock();
  out.error =
      requests_.add(session, token, name, clock.now_mono_ns(), clock.now_utc_us(), out.request);
  if (out.error) return out;
  if (!lease.held()) {
    grant(out.request.id, "nobody held the lease");
    out.granted = true;
    return out;
  }
  broadcast();
  return out;
}

std::optional<proto::FieldError> PilotHandover::answer(std::uint64_t id, bool grant_it,
                                                       const std::string& by) {
  if (requests_.find(id) == nullptr) {
    std::string waiting;
    for (const auto& r : requests_.pending()) {
      waiting += (waiting.empty() ? "" : ", ") + std::to_string(r.id) + " (" + r.name + ")";
    }
    const auto o = requests_.outcome(id);
    return proto::FieldError{
        "not_found",
        "request " + std::to_string(id) +
            (o ? std::string(" is ") + to_string(o->first) + " already" : " is not known") +
            (waiting.empty() ? "; no request is waiting" : "; waiting: " + waiting),
        "request_id"};
  }
  if (grant_it) {
    grant(id, "granted by '" + by + "'");
    return std::nullopt;
  }
  if (auto r = requests_.close(id, RequestOutcome::kDenied, "the pilot '" + by + "' declined")) {
    tell(*r, RequestOutcome::kDenied, "the pilot '" + by + "' declined");
  }
  broadcast();
  return std::nullopt;
}

void PilotHandover::session_closed(std::uint64_t session) {
  if (requests_.cancel_session(session, "the requester's console disconnected")) broadcast();
}

void PilotHandover::grant(std::uint64_t id, const std::string& why) {
  auto& lease = gateway_.lease();
  const std::string before = lease.held() ? lease.info().name : std::string();
  const std::string message = "you are the pilot now (" + why + ")";
  auto r = requests_.close(id, RequestOutcome::kGranted, message);
  if (!r) return;
  const auto& clock = gateway_.clock();
  if (r->session != 0) {
    lease.hand_to_ws(r->session, r->name, clock.now_mono_ns(), clock.now_utc_us());
  } else {
    lease.hand_to_rest(r->token, r->name, clock.now_mono_ns(), clock.now_utc_us());
  }
  tell(*r, RequestOutcome::kGranted, message);
  gateway_.raise_alert(vehicle::safety::AlertSeverity::kInfo, "pilot_handover",
                       "the pilot is '" + r->name + "' now" +
                           (before.empty() ? std::string() : ", after '" + before + "'") + " (" +
                           why + "); thrusters neutral until the new pilot's input arrives");
  // The control loop forgets the old pilot's input (neutral for the switch); the hub tells
  // every client the new state and lease.
  gateway_.pilot_changed();
}

void PilotHandover::tell(const PilotRequest& r, RequestOutcome outcome,
                         const std::string& message) {
  if (r.session == 0) return;  // a REST requester asks GET /api/v1/pilot/requests/{id}
  hub_.send_to(r.session, json{{"type", "pilot_answer"},
                               {"request_id", r.id},
                               {"outcome", to_string(outcome)},
                               {"message", message}});
}

void PilotHandover::tick() {
  if (stopped_) return;
  const std::int64_t now = gateway_.clock().now_mono_ns();
  bool changed = false;
  for (const auto& r : requests_.expire(now)) {
    tell(r, RequestOutcome::kExpired,
         "the pilot did not answer within " + seconds(requests_.timeout_ns()) + "; ask again");
    changed = true;
  }
  const auto& lease = gateway_.lease();
  // A requester that took the lease some other way (a pilot hello, POST /pilot) waits no more.
  std::vector<std::uint64_t> seated;
  for (const auto& r : requests_.pending()) {
    if (r.session != 0 ? lease.held_by_session(r.session) : !lease.check_token(r.token)) {
      seated.push_back(r.id);
    }
  }
  for (const auto id : seated) {
    if (auto r = requests_.close(id, RequestOutcome::kGranted, "you took the lease")) {
      tell(*r, RequestOutcome::kGranted, "you took the lease");
      changed = true;
    }
  }
  if (!requests_.empty()) {
    const auto oldest = requests_.pending().front().id;
    if (!lease.held()) {
      grant(oldest, "the lease was free");
      changed = false;  // grant told everyone
    } else if (lease.idle_ns(now) > lease.timeout_ns()) {
      grant(oldest, "the pilot '" + lease.info().name + "' sent nothing for " +
                        seconds(lease.idle_ns(now)));
      changed = false;
    }
  }
  if (changed) broadcast();
  timer_.expires_after(kTick);
  timer_.async_wait([this](error_code ec) {
    if (!ec) tick();
  });
}

json PilotHandover::lease_json() const {
  const auto p = gateway_.lease().info();
  json pilot = proto::pilot_json(p);
  if (p.held && p.session != 0) pilot["session"] = "s" + std::to_string(p.session);
  json requests = json::array();
  for (const auto& r : requests_.pending()) {
    json j = {{"id", r.id},
              {"name", r.name},
              {"via", r.session != 0 ? "ws" : "rest"},
              {"t_utc_us", r.t_utc_us},
              {"expires_utc_us", r.expires_utc_us}};
    if (r.session != 0) j["session"] = "s" + std::to_string(r.session);
    requests.push_back(std::move(j));
  }
  return {{"pilot", pilot},
          {"requests", requests},
          {"request_timeout_s", static_cast<double>(requests_.timeout_ns()) / 1e9},
          {"lease_timeout_s", static_cast<double>(gateway_.lease().timeout_ns()) / 1e9}};
}

json PilotHandover::lease_message() const {
  json j = lease_json();
  j["type"] = "pilot_lease";
  return j;
}

std::optional<json> PilotHandover::request_json(std::uint64_t id) const {
  const auto o = requests_.outcome(id);
  if (!o) return std::nullopt;
  json j = {{"id", id}, {"state", to_string(o->first)}, {"message", o->second}};
  if (const auto* r = requests_.find(id)) j["expires_utc_us"] = r->expires_utc_us;
  return j;
}

void PilotHandover::broadcast() {
  hub_.broadcast(lease_message());
}

}  // namespace scorpion::server
