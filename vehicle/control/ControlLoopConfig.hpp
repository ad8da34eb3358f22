#pragma once

#include "vehicle/control/ControlMode.hpp"
#include "vehicle/control/InputMapping.hpp"
#include "vehicle/control/ModeController.hpp"
#include "vehicle/nav/NavEstimator.hpp"
#include "vehicle/safety/SupervisorThresholds.hpp"

namespace scorpion::vehicle::control {

struct ControlLoopConfig {
  double rate_hz = 200;  // 50-400
  // SCHED_FIFO priority of the loop's thread (1-99; 0 = the normal scheduler). Video encoding
  // and rendering share the Pi's cores: a real-time loop keeps its period under that load.
  int realtime_priority = 20;
  double input_timeout_s = 0.5;    // stale pilot input -> neutral
  double failsafe_disarm_s = 3.0;  // further stale time before disarming (0 = never)
  ControlMode initial_mode = ControlMode::kStabilize;
  double initial_gain = 0.5;  // 0.25-1.0 in steps of 0.25
  InputMappingConfig mapping{};
  ModeGains gains{};
  nav::NavConfig nav{};
  safety::SupervisorThresholds alerts{};
  // Optional automatic responses (off by default: the pilot decides).
  bool surface_on_leak = false;   // on a leak: depth hold with the setpoint at the surface
  bool hold_on_dvl_loss = false;  // on a DVL loss in manual or stabilize: depth hold

  // Throws std::invalid_argument naming the field, the value and what is allowed.
  void validate() const;
};

}  // namespace scorpion::vehicle::control
