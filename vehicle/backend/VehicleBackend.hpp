#pragma once

#include <string>
#include <system_error>

#include "vehicle/core/VehicleState.hpp"

namespace scorpion::vehicle::backend {

// What a backend takes from the control loop.
struct BackendCapabilities {
  bool per_thruster_outputs = true;  // true: we allocate; false: a 6-DoF effort (ArduSub mixes)
  bool has_position = false;         // a position source (DVL/USBL) is fitted
  int thruster_count = 0;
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
};

}  // namespace scorpion::vehicle::backend
