#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "server/Net.hpp"
#include "server/VehicleGateway.hpp"

namespace scorpion::server {

class WsSession;
class PilotHandover;
namespace manipulator {
class ManipulatorService;
}
namespace faults {
class FaultService;
}
namespace photosphere {
class PhotosphereService;
}

// Every WebSocket client: telemetry pushed at a fixed rate and detections as cameras produce
// them (serialised once for all, newest wins per client and per camera), state changes and
// alerts broadcast at once and never dropped.
class WsHub {
 public:
  WsHub(net::io_context& ioc, VehicleGateway& gateway, double telemetry_hz);

  void start();
  void stop();
  // Server shutdown: every session closes its socket (their strands finish them).
  void close_all();
  void join(const std::shared_ptr<WsSession>& s);
  void leave(std::uint64_t id);
  void broadcast(const nlohmann::json& msg);
  // One session's reliable message (nothing if it has gone).
  void send_to(std::uint64_t id, const nlohmann::json& msg);
  // A camera's detections: a slow client gets the newest, never a backlog (nor a cut).
  void broadcast_detections(const std::string& camera, const nlohmann::json& msg);
  // The current state message (armed, mode, pilot, link), sent to all or to one.
  [[nodiscard]] nlohmann::json state_message() const;
  void broadcast_state();
  [[nodiscard]] std::size_t size() const { return sessions_.size(); }
  [[nodiscard]] double telemetry_hz() const { return hz_; }
  // The arms: their state goes out with every other telemetry tick; sessions command them.
  void set_manipulators(manipulator::ManipulatorService* m) { manipulators_ = m; }
  [[nodiscard]] manipulator::ManipulatorService* manipulators() const { return manipulators_; }
  // The simulator's faults (server/faults) that sessions inject and clear.
  void set_faults(faults::FaultService* f) { faults_ = f; }
  [[nodiscard]] faults::FaultService* faults() const { return faults_; }
  // The photosphere's sweep that the pilot starts and aborts.
  void set_photosphere(photosphere::PhotosphereService* p) { photosphere_ = p; }
  [[nodiscard]] photosphere::PhotosphereService* photosphere() const { return photosphere_; }
  // The simulated tether: down cuts every socket (as a cable would, without a close frame)
  // and new /ws upgrades are refused with the reason until it is up again; a delay holds
  // back everything sent to the consoles by that much.
  void set_tether_down(bool down, const std::string& reason);
  [[nodiscard]] bool tether_down() const { return tether_down_; }
  [[nodiscard]] const std::string& tether_reason() const { return tether_reason_; }
  void set_delay(std::chrono::milliseconds d) { delay_ = d; }
  // The pilot hand-over: every change of pilot also goes out as `pilot_lease`.
  void set_handover(PilotHandover* h) { handover_ = h; }
  [[nodiscard]] PilotHandover* handover() const { return handover_; }

 private:
  void tick();
  // Runs send now, or after the simulated tether's delay.
  void deliver(std::function<void()> send);

  VehicleGateway& gateway_;
  net::steady_timer timer_;
  double hz_;
  std::chrono::steady_clock::time_point next_{};
  std::uint64_t telemetry_seq_ = 0;
  std::uint64_t last_cycle_ = 0;
  std::map<std::uint64_t, std::weak_ptr<WsSession>> sessions_;
  bool stopped_ = false;
  manipulator::ManipulatorService* manipulators_ = nullptr;
  faults::FaultService* faults_ = nullptr;
  photosphere::PhotosphereService* photosphere_ = nullptr;
  net::io_context& ioc_;
  bool tether_down_ = false;
  std::string tether_reason_;
  std::chrono::milliseconds delay_{0};
  PilotHandover* handover_ = nullptr;
};

}  // namespace scorpion::server
