#pragma once

#include <deque>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "server/Net.hpp"
#include "server/ParameterTable.hpp"
#include "server/PilotLease.hpp"
#include "server/ThrusterPanel.hpp"
#include "server/alerts/AlertBook.hpp"
#include "vehicle/control/ControlLoop.hpp"

namespace scorpion::server {

// The network side's one door to the control loop. Runs on the network thread: it queues
// commands, polls the loop's event ring (200 Hz) to complete them, and hands alerts and state
// changes to whoever listens. It also owns the pilot lease, so that every change of pilot
// reaches the control loop.
class VehicleGateway {
 public:
  using Done = std::function<void(const vehicle::control::ControlEvent&)>;
  using Listener = std::function<void(const vehicle::control::ControlEvent&, std::uint64_t seq)>;
  using PilotListener = std::function<void()>;
  // A command the loop answered (or refused): what it was, in words ("set_mode depth_hold"), and
  // the answer. Network thread.
  using CommandListener =
      std::function<void(const std::string& command, const vehicle::control::ControlEvent& answer)>;
  // An alert message (raised, repeated, cleared) or an alert_ack, for every client.
  using AlertListener = std::function<void(const nlohmann::json&)>;

  // Answers a parameter change: an error, or the persistence report (ParameterTable::persist).
  using ParameterDone =
      std::function<void(const std::optional<proto::FieldError>& err, const nlohmann::json& saved)>;

  VehicleGateway(net::io_context& ioc, vehicle::control::ControlLoop& loop,
                 const vehicle::core::Clock& clock, const ServerConfig& cfg);

  void start();
  void stop();

  // Sends a command; done runs on the network thread with the loop's answer (or a timeout).
  void command(vehicle::control::ControlCommand cmd, Done done);
  // A pilot snapshot: stamped with the receive time here, then queued.
  void input(vehicle::control::PilotInput in);

  PilotLease& lease() { return lease_; }
  ParameterTable& parameters() { return params_; }
  const ThrusterPanel& thrusters() const { return thrusters_; }
  // Checks, applies through the loop's queue, then saves to the config file. `field` is what an
  // error names for the value ("value" over REST and WebSocket alike).
  void set_parameter(const std::string& name, const nlohmann::json& value, const std::string& field,
                     ParameterDone done);
  // Takes a thruster out of the allocation or puts it back; the index must already be checked.
  void set_thruster(int index, bool enabled, Done done);
  // Tell the loop (and the listeners) that the pilot changed or was lost.
  void pilot_changed();
  void pilot_lost();

  bool snapshot(vehicle::control::ControlSnapshot& out) const {
    return loop_.snapshots().read(out);
  }
  [[nodiscard]] const alerts::AlertBook& alerts() const { return alerts_; }
  // The pilot acknowledges a critical alert: every console is told (its sound stops).
  std::optional<proto::FieldError> acknowledge_alert(std::uint64_t alert_id, const std::string& by);
  // Raise an alert from the network side (same ids and history as the loop's alerts): a
  // one-off event, or a condition kept in force until it is raised again with active false.
  void raise_alert(vehicle::safety::AlertSeverity sev, std::string_view code,
                   std::string_view message);
  void raise_condition(vehicle::safety::AlertSeverity sev, std::string_view code,
                       std::string_view message, bool active);

  // Listeners, each added to those before (the hub, the mission log), called in that order.
  void on_event(Listener l) { listeners_.push_back(std::move(l)); }
  void on_pilot(PilotListener l) { pilot_listeners_.push_back(std::move(l)); }
  void on_alert(AlertListener l) { alert_listeners_.push_back(std::move(l)); }
  void on_command(CommandListener l) { command_listeners_.push_back(std::move(l)); }
  [[nodiscard]] const vehicle::core::Clock& clock() const { return clock_; }
  // The running value (parameters may have changed it since start-up).
  [[nodiscard]] double input_timeout_s() const { return params_.config().control.input_timeout_s; }

 private:
  void poll();
  void dispatch(const vehicle::control::ControlEvent& e, std::uint64_t seq);
  void raise(vehicle::safety::AlertSeverity sev, std::string_view code, std::string_view message,
             bool condition, bool active);

  vehicle::control::ControlLoop& loop_;
  const vehicle::core::Clock& clock_;
  net::steady_timer timer_;
  PilotLease lease_;
  ParameterTable params_;
  ThrusterPanel thrusters_;
  std::uint64_t next_id_ = 1;
  std::uint64_t cursor_ = 0;
  struct Pending {
    Done done;
    std::int64_t deadline_ns;
  };
  std::map<std::uint64_t, Pending> pending_;
  alerts::AlertBook alerts_;
  void tell_alert(const nlohmann::json& msg) const {
    for (const auto& l : alert_listeners_) l(msg);
  }
  void tell_pilot() const {
    for (const auto& l : pilot_listeners_) l();
  }
  std::vector<Listener> listeners_;
  std::vector<AlertListener> alert_listeners_;
  std::vector<PilotListener> pilot_listeners_;
  std::vector<CommandListener> command_listeners_;
  bool stopped_ = false;
};

}  // namespace scorpion::server
