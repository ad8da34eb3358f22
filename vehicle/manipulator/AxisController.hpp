#pragma once

#include <string_view>

#include "vehicle/manipulator/AxisSpec.hpp"

namespace scorpion::vehicle::manipulator {

enum class AxisState { kIdle, kMoving, kAtLimit, kGripping, kHolding };
[[nodiscard]] std::string_view to_string(AxisState s);

struct AxisFeedback {
  double position = 0;
  double current_a = 0;
};

// One axis: the operator's velocity command ramped, tapered near and stopped at the soft
// limits, and for a gripper grip-and-hold: closing that meets resistance (the motor current
// above its threshold for a moment) stops and holds with a small duty until told to open.
// Pure: time comes in as dt.
class AxisController {
 public:
  explicit AxisController(AxisSpec spec) : spec_(std::move(spec)) {}

  // cmd in [-1, 1] (NaN is treated as 0; a gripper closes on negative commands); returns the
  // motor duty in [-1, 1].
  double step(double cmd, double dt_s, const AxisFeedback& fb);
  // Immediate stop without leaving a held grip: the dead-man and the failsafes use it.
  void stop();

  [[nodiscard]] AxisState state() const { return state_; }
  [[nodiscard]] double velocity_ref() const { return v_ref_; }
  [[nodiscard]] const AxisSpec& spec() const { return spec_; }

 private:
  [[nodiscard]] double limit(double v, double position);

  AxisSpec spec_;
  AxisState state_ = AxisState::kIdle;
  double v_ref_ = 0;
  double over_current_s_ = 0;
};

}  // namespace scorpion::vehicle::manipulator
