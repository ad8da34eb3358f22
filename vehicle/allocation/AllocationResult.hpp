#pragma once

#include <array>

#include "vehicle/allocation/EffectivenessMatrix.hpp"

namespace scorpion::vehicle::allocation {

enum class AllocationStatus {
  kOptimal,         // the allocator's own answer, complete (for BVLS: the exact optimum)
  kIterationLimit,  // the iteration cap stopped the solver: the best feasible iterate
  kInvalidInput,    // a non-finite demand or unusable limits: every thruster at neutral
};

[[nodiscard]] constexpr const char* to_string(AllocationStatus s) {
  switch (s) {
    case AllocationStatus::kOptimal:
      return "optimal";
    case AllocationStatus::kIterationLimit:
      return "iteration_limit";
    case AllocationStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

// One cycle's allocation. Fixed-size storage only, so it can be returned in the control loop.
struct AllocationResult {
  int thruster_count = 0;
  // The allocator's answer within the limits, before the current budget and the ESC.
  ThrustVector solution_n;
  // solution_n after the current budget: what the ESCs are asked for. Feed it back as the
  // next cycle's slew reference (the delivered thrust would pin a stopped thruster at 0 when
  // the slew step is smaller than the dead-band start thrust).
  ThrustVector command_n;
  // What the thrusters deliver: after the current budget, the dead-band start/stop
  // hysteresis and PWM quantisation (hull force along each axis, N).
  ThrustVector thrust_n;
  ThrustVector pwm_us;
  ThrustVector current_a;
  double total_current_a = 0;
  // 1 unless the current budget scaled the solution down (the wrench keeps its direction).
  double current_scale = 1;
  bool current_limited = false;

  Wrench tau_desired = Wrench::Zero();
  Wrench tau_achieved = Wrench::Zero();  // B * thrust_n: feed it to anti-windup
  // Both in the allocator's weighted space W (per-axis scaling by capacity): the error
  // ||W (tau_achieved - tau_desired)|| and the angle between W tau_desired and W tau_achieved
  // (0 when either is zero).
  double weighted_error = 0;
  double angle_rad = 0;

  // solution_n at a bound of a thruster whose bounds are not a single point.
  std::array<bool, core::kMaxThrusters> saturated{};
  int iterations = 0;
  AllocationStatus status = AllocationStatus::kOptimal;
};

}  // namespace scorpion::vehicle::allocation
