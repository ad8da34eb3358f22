#pragma once

#include <string>
#include <system_error>

#include "vehicle/core/VehicleState.hpp"
#include "vehicle/sim/faults/FaultSet.hpp"

namespace scorpion::vehicle::backend {

// What a backend takes from the control loop, read once when the loop is built.
struct BackendCapabilities {
  // true: the loop allocates and writes thrust_n and pwm_us per thruster; false: the loop
  // writes the wrench as a per-axis effort and does not allocate (ArduSub mixes itself).
  bool per_thruster_outputs = true;
  bool has_position = false;  // a position source (DVL/USBL) is fitted
  int thruster_count = 0;
  // The actuator groups beyond thrusters it drives (see ActuatorCommand for their units).
  int manipulator_count = 0;
  int light_count = 0;
  int servo_count = 0;
};

// The vehicle as the control loop sees it. Lifecycle (as ros2_control):
// configure -> activate (armed) -> deactivate (neutral + disarmed) -> shutdown.
// write() while not active is an error, never a silent spin.
class VehicleBackend {
 public:
  virtual ~VehicleBackend() = default;

  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual BackendCapabilities capabilities() const = 0;

  virtual std::error_code configure() = 0;
  virtual std::error_code activate() = 0;
  // Outputs go to neutral before this returns.
  virtual std::error_code deactivate() = 0;
  virtual void shutdown() = 0;
  [[nodiscard]] virtual bool active() const = 0;

  // The newest measurements at time now (the simulator advances its physics to now).
  virtual core::VehicleState read(std::int64_t now_mono_ns) = 0;
  // Applies one cycle's outputs. A neutral command is accepted in any state, so a
  // shutdown path can always make the vehicle safe.
  virtual std::error_code write(const core::ActuatorCommand& cmd) = 0;

  // Injected faults (the simulator's instructor tools). A real vehicle has its own faults and
  // takes none: std::errc::operation_not_supported. A vehicle fault's parameters outside the
  // catalogue, or a camera or tether fault (the server's), are std::errc::invalid_argument.
  virtual std::error_code set_fault(sim::faults::FaultKind /*kind*/,
                                    const std::array<double, 2>& /*params*/,
                                    std::int64_t /*now_mono_ns*/) {
    return std::make_error_code(std::errc::operation_not_supported);
  }
  virtual std::error_code clear_fault(sim::faults::FaultKind /*kind*/) {
    return std::make_error_code(std::errc::operation_not_supported);
  }
  // The faults in force, or nullptr for a backend that takes none.
  [[nodiscard]] virtual const sim::faults::FaultSet* faults() const { return nullptr; }
};

}  // namespace scorpion::vehicle::backend
