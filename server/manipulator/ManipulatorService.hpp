#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "proto/FieldReader.hpp"
#include "vehicle/core/Clock.hpp"
#include "vehicle/manipulator/Manipulator.hpp"
#include "vehicle/sim/arm/SimArm.hpp"

namespace scorpion::server::manipulator {

// The vehicle's manipulators at 100 Hz on a thread of their own (never the control loop's):
// each arm's controllers, its dead-man, and what drives it. With the simulator that is a
// simulated arm (Stinger holds a 30 mm pipe within reach of its gripper); the BTS7960 drive of
// a real arm is in vehicle/manipulator/hw and not yet configurable here.
class ManipulatorService {
 public:
  ManipulatorService(const vehicle::core::Clock& clock, bool simulated);
  ~ManipulatorService();
  ManipulatorService(const ManipulatorService&) = delete;
  ManipulatorService& operator=(const ManipulatorService&) = delete;

  void start();
  void stop();

  // The operator's velocities for one arm, by axis name ({"gripper": -1}) or as a list in
  // axis order; axes not named are 0. An error names the field; nothing changes then.
  std::optional<proto::FieldError> command(const std::string& arm, const nlohmann::json& axes,
                                           const std::string& field_prefix = "axes");
  // Every arm stopped at once (pilot lost, disarm); held grips stay held.
  void stop_all();
  // {"arms": [{"name", "simulated", "stale", "axes": [{"name", "kind", "state", "position",
  // "turns", "current_a", "duty", "min", "max"}], "jaw_force_n"}]}
  [[nodiscard]] nlohmann::json state_json() const;
  [[nodiscard]] bool empty() const { return arms_.empty(); }
  // Runs one control period now (tests drive the service in simulated time with this).
  void step(double dt_s);

 private:
  struct Arm {
    vehicle::manipulator::Manipulator ctl;
    std::unique_ptr<vehicle::sim::arm::SimArm> sim;
  };
  void run();

  const vehicle::core::Clock& clock_;
  mutable std::mutex mu_;
  std::vector<Arm> arms_;
  std::thread thread_;
  std::atomic<bool> running_{false};
};

}  // namespace scorpion::server::manipulator
