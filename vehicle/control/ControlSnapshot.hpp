#pragma once

#include <array>
#include <cstdint>

#include "vehicle/control/ControlMode.hpp"
#include "vehicle/core/VehicleState.hpp"
#include "vehicle/sim/faults/FaultSet.hpp"

namespace scorpion::vehicle::control {

// Everything the control loop publishes once per cycle (plain data for LatestValue).
struct ControlSnapshot {
  std::uint64_t cycle = 0;
  core::VehicleState state{};
  bool armed = false;
  ControlMode mode = ControlMode::kManual;
  bool input_stale = true;
  double input_age_s = 0;
  std::int64_t input_seq = 0;
  double gain = 1.0;
  std::array<double, 6> wrench_demand{};
  std::array<double, 6> wrench_achieved{};
  std::array<double, 6> axis_capacity{};
  int thruster_count = 0;
  std::array<double, core::kMaxThrusters> thrust_cmd_n{};
  std::array<double, core::kMaxThrusters> thrust_max_n{};  // forward limit, for percentages
  std::array<bool, core::kMaxThrusters> thruster_enabled{};
  // The allocation's own figures for this cycle (neutral while disarmed: 1500 us, 0 A).
  std::array<double, core::kMaxThrusters> pwm_us{};
  std::array<double, core::kMaxThrusters> current_a{};  // estimated from the T200 table
  std::array<bool, core::kMaxThrusters> saturated{};    // at its thrust limit (slew aside)
  std::array<double, 6> axis_capacity_nominal{};        // every thruster enabled, same budget
  std::array<double, 6> incremental_held{};             // incremental thrust: what is held (N, N m)
  bool blending = false;                                // a mode switch is still being blended
  bool depth_held = false;
  double depth_setpoint_m = 0;
  bool heading_held = false;
  double heading_setpoint_rad = 0;
  bool position_held = false;  // station keeping: the NED setpoint below
  double north_setpoint_m = 0;
  double east_setpoint_m = 0;
  bool weathervane = false;  // station keeping: the held heading follows the current
  // The photosphere's yaw sweep: state (YawSweep::State), measured turn, frames due so far (a
  // frame is grabbed each time it rises), frames in a sweep, why it stopped when aborted.
  std::uint8_t sweep_state = 0;
  double sweep_turned_rad = 0;
  double sweep_progress = 0;
  int sweep_frames_due = 0;
  int sweep_frame_count = 0;
  std::uint32_t sweep_id = 0;  // rises with every start
  std::array<char, 24> sweep_reason{};
  // The simulator's injected faults (faults_supported false on a real backend).
  bool faults_supported = false;
  sim::faults::FaultSet faults{};
  double nav_sigma_m = 0;  // 1-sigma horizontal uncertainty of state.position_ned
  double loop_period_s = 0;
  // The measured period over the last completed window of about 1 s (LoopTiming).
  double loop_p50_us = 0;
  double loop_p99_us = 0;
  double loop_max_us = 0;
  int loop_overruns = 0;  // periods over 1.5x nominal in that window
  std::uint64_t loop_windows = 0;
};

}  // namespace scorpion::vehicle::control
