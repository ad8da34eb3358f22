#include "vehicle/manipulator/AxisController.hpp"

#include <algorithm>
#include <cmath>

namespace scorpion::vehicle::manipulator {
namespace {

constexpr double kOpenThreshold = 0.05;  // a command this far toward opening releases a hold

}  // namespace

std::string_view to_string(AxisState s) {
  switch (s) {
    case AxisState::kIdle:
      return "idle";
    case AxisState::kMoving:
      return "moving";
    case AxisState::kAtLimit:
      return "at_limit";
    case AxisState::kGripping:
      return "gripping";
    case AxisState::kHolding:
      return "holding";
  }
  return "idle";
}

double AxisController::limit(double v, double position) {
  const auto& lo = spec_.min_position;
  const auto& hi = spec_.max_position;
  if (spec_.kind == AxisKind::kContinuous || !lo || !hi) return v;
  const double zone = spec_.slow_zone * (*hi - *lo);
  if ((v > 0 && position >= *hi) || (v < 0 && position <= *lo)) return 0;
  // Taper linearly from full speed to 10 % over the last `zone` before a limit.
  const double room = v > 0 ? *hi - position : position - *lo;
  if (zone > 0 && room < zone) {
    const double scale = 0.1 + 0.9 * std::max(0.0, room) / zone;
    const double cap = spec_.max_speed * scale;
    return std::clamp(v, -cap, cap);
  }
  return v;
}

double AxisController::step(double cmd, double dt_s, const AxisFeedback& fb) {
  if (!std::isfinite(cmd)) cmd = 0;
  cmd = std::clamp(cmd, -1.0, 1.0);
  const bool gripper = spec_.kind == AxisKind::kGripper;

  if (state_ == AxisState::kHolding) {
    if (cmd <= kOpenThreshold) return -spec_.hold_duty;  // keep squeezing, gently
    state_ = AxisState::kMoving;
    v_ref_ = 0;
  }

  const double target = cmd * spec_.max_speed;
  const double dv = spec_.accel * dt_s;
  v_ref_ = std::clamp(target, v_ref_ - dv, v_ref_ + dv);
  const double limited = limit(v_ref_, fb.position);
  const bool at_limit = limited == 0 && v_ref_ != 0;
  v_ref_ = limited;

  if (gripper && v_ref_ < 0 && spec_.grip_current_a > 0) {
    over_current_s_ = fb.current_a >= spec_.grip_current_a ? over_current_s_ + dt_s : 0;
    if (over_current_s_ >= spec_.grip_confirm_s) {
      state_ = AxisState::kHolding;
      v_ref_ = 0;
      over_current_s_ = 0;
      return -spec_.hold_duty;
    }
    state_ = over_current_s_ > 0 ? AxisState::kGripping : AxisState::kMoving;
  } else {
    over_current_s_ = 0;
    state_ = at_limit ? AxisState::kAtLimit : (v_ref_ != 0 ? AxisState::kMoving : AxisState::kIdle);
  }
  return std::clamp(v_ref_ / spec_.max_speed, -1.0, 1.0);
}

void AxisController::stop() {
  v_ref_ = 0;
  over_current_s_ = 0;
  if (state_ != AxisState::kHolding) state_ = AxisState::kIdle;
}

}  // namespace scorpion::vehicle::manipulator
