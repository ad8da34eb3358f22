#include "server/VehicleGateway.hpp"

#include <iostream>

#include "proto/ServerMessages.hpp"
#include "vehicle/control/ControlMode.hpp"
#include "vehicle/sim/faults/FaultKind.hpp"

namespace scorpion::server {

using vehicle::control::ControlCommand;
using vehicle::control::ControlEvent;

namespace {
constexpr std::int64_t kCommandTimeoutNs = 2'000'000'000;
}  // namespace

VehicleGateway::VehicleGateway(net::io_context& ioc, vehicle::control::ControlLoop& loop,
                               const vehicle::core::Clock& clock, const ServerConfig& cfg)
    : loop_(loop),
      clock_(clock),
      timer_(ioc),
      lease_(static_cast<std::int64_t>(cfg.auth.lease_timeout_s * 1e9)),
      params_(cfg),
      thrusters_(cfg.thrusters, cfg.allocation.bus_voltage_v),
      alerts_(cfg.control.alerts.repeat_s) {}

void VehicleGateway::set_parameter(const std::string& name, const nlohmann::json& value,
                                   const std::string& field, ParameterDone done) {
  ControlCommand cmd;
  nlohmann::json previous;
  if (auto err = params_.prepare(name, value, field, cmd, previous)) {
    done(err, nullptr);
    return;
  }
  command(cmd, [this, name, previous, done = std::move(done)](const ControlEvent& e) {
    if (!e.ok) {
      // The loop did not take it (queue full, no answer): the running value stays the old one.
      params_.revert(name, previous);
      done(proto::FieldError{std::string(e.code_str()), std::string(e.message_str()), ""}, nullptr);
      return;
    }
    done(std::nullopt, params_.persist(name));
  });
}

void VehicleGateway::set_thruster(int index, bool enabled, Done done) {
  ControlCommand cmd;
  cmd.kind = ControlCommand::Kind::kSetThrusterEnabled;
  cmd.thruster = index;
  cmd.enabled = enabled;
  command(cmd, std::move(done));
}

void VehicleGateway::start() {
  cursor_ = loop_.events().head();
  poll();
}

void VehicleGateway::stop() {
  stopped_ = true;
  timer_.cancel();
}

namespace {

// A command in words, for the mission log.
std::string command_words(const ControlCommand& c) {
  using K = ControlCommand::Kind;
  switch (c.kind) {
    case K::kArm:
      return "arm";
    case K::kDisarm:
      return "disarm";
    case K::kSetMode:
      return "set_mode " + std::string(vehicle::control::to_string(c.mode));
    case K::kSetThrusterEnabled:
      return "set_thruster " + std::to_string(c.thruster) + (c.enabled ? " on" : " off");
    case K::kSetTuning:
      return "set_parameters";
    case K::kSetFault:
      return "set_fault " + std::string(vehicle::sim::faults::to_string(c.fault));
    case K::kClearFault:
      return "clear_fault " + std::string(vehicle::sim::faults::to_string(c.fault));
    case K::kStartSweep:
      return "start_sweep";
    case K::kAbortSweep:
      return "abort_sweep";
    case K::kInput:
      return "input";
    case K::kPilotChanged:
      return "pilot_changed";
    case K::kPilotLost:
      return "pilot_lost";
  }
  return "command";
}

}  // namespace

void VehicleGateway::command(ControlCommand cmd, Done done) {
  cmd.id = next_id_++;
  if (!command_listeners_.empty()) {
    // Told before the caller, so a log has the command before what it caused.
    done = [this, words = command_words(cmd), d = std::move(done)](const ControlEvent& e) {
      for (const auto& l : command_listeners_) l(words, e);
      d(e);
    };
  }
  if (!loop_.submit(cmd)) {
    ControlEvent e;
    e.kind = ControlEvent::Kind::kCommandResult;
    e.ok = false;
    e.set_code("busy");
    e.set_message("the control loop's command queue is full; try again");
    done(e);
    return;
  }
  pending_.emplace(cmd.id, Pending{std::move(done), clock_.now_mono_ns() + kCommandTimeoutNs});
}

void VehicleGateway::input(vehicle::control::PilotInput in) {
  in.t_rx_mono_ns = clock_.now_mono_ns();
  lease_.input_received(in.t_rx_mono_ns);
  ControlCommand c;
  c.kind = ControlCommand::Kind::kInput;
  c.input = in;
  loop_.submit(c);  // a full queue drops this snapshot; the next one (<= 50 ms) carries the same
}

void VehicleGateway::pilot_changed() {
  ControlCommand c;
  c.kind = ControlCommand::Kind::kPilotChanged;
  loop_.submit(c);
  tell_pilot();
}

void VehicleGateway::pilot_lost() {
  ControlCommand c;
  c.kind = ControlCommand::Kind::kPilotLost;
  loop_.submit(c);
  tell_pilot();
}

void VehicleGateway::raise_alert(vehicle::safety::AlertSeverity sev, std::string_view code,
                                 std::string_view message) {
  raise(sev, code, message, /*condition=*/false, /*active=*/true);
}

void VehicleGateway::raise_condition(vehicle::safety::AlertSeverity sev, std::string_view code,
                                     std::string_view message, bool active) {
  raise(sev, code, message, /*condition=*/true, active);
}

void VehicleGateway::raise(vehicle::safety::AlertSeverity sev, std::string_view code,
                           std::string_view message, bool condition, bool active) {
  ControlEvent e;
  e.kind = ControlEvent::Kind::kAlert;
  e.t_mono_ns = clock_.now_mono_ns();
  e.t_utc_us = clock_.now_utc_us();
  e.severity = sev;
  e.condition = condition;
  e.alert_active = active;
  e.set_code(code);
  e.set_message(message);
  dispatch(e, 0);
}

std::optional<proto::FieldError> VehicleGateway::acknowledge_alert(std::uint64_t alert_id,
                                                                   const std::string& by) {
  nlohmann::json msg;
  if (auto err =
          alerts_.acknowledge(alert_id, by, clock_.now_mono_ns(), clock_.now_utc_us(), msg)) {
    return err;
  }
  std::clog << "scorpiond: alert " << alert_id << " acknowledged by " << by << "\n";
  tell_alert(msg);
  return std::nullopt;
}

void VehicleGateway::dispatch(const ControlEvent& e, std::uint64_t seq) {
  if (e.kind == ControlEvent::Kind::kCommandResult) {
    const auto it = pending_.find(e.command_id);
    if (it != pending_.end()) {
      auto done = std::move(it->second.done);
      pending_.erase(it);
      done(e);
    }
    return;
  }
  if (e.kind == ControlEvent::Kind::kAlert) {
    const nlohmann::json msg = alerts_.record(e, clock_.now_mono_ns());
    // The server's own log has every alert, raised and cleared, as one line each.
    std::clog << "scorpiond: alert " << msg["id"] << " " << msg["severity"].get<std::string>()
              << " " << msg["code"].get<std::string>() << (e.alert_active ? "" : " cleared") << ": "
              << msg["message"].get<std::string>() << "\n";
    tell_alert(msg);
    return;
  }
  for (const auto& l : listeners_) l(e, seq);
}

void VehicleGateway::poll() {
  const std::uint64_t head = loop_.events().head();
  if (head > cursor_ + loop_.events().capacity()) {
    // Never expected at 200 Hz polling; said loudly if the network thread was starved.
    cursor_ = head - loop_.events().capacity();
    raise_alert(vehicle::safety::AlertSeverity::kWarning, "events_lost",
                "the network thread fell behind the control loop and lost events");
  }
  while (cursor_ < head) {
    ControlEvent e;
    if (loop_.events().read(cursor_ + 1, e)) dispatch(e, cursor_ + 1);
    ++cursor_;
  }
  const std::int64_t now = clock_.now_mono_ns();
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now > it->second.deadline_ns) {
      ControlEvent e;
      e.kind = ControlEvent::Kind::kCommandResult;
      e.ok = false;
      e.set_code("timeout");
      e.set_message("the control loop did not answer within 2 s; check that it is running");
      auto done = std::move(it->second.done);
      it = pending_.erase(it);
      done(e);
    } else {
      ++it;
    }
  }
  if (lease_.expire_rest(now)) pilot_lost();
  for (const auto& m : alerts_.due_repeats(now)) {
    tell_alert(m);
  }
  if (stopped_) return;
  timer_.expires_after(std::chrono::milliseconds(5));
  timer_.async_wait([this](error_code ec) {
    if (!ec) poll();
  });
}

}  // namespace scorpion::server
