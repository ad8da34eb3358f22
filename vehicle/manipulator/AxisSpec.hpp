#pragma once

#include <optional>
#include <string>

namespace scorpion::vehicle::manipulator {

// How an axis moves: a joint between soft limits, a wrist that turns without limit (the
// coaxial drive), or a gripper whose jaws a lead screw opens and closes.
enum class AxisKind { kJoint, kContinuous, kGripper };

// One motorised axis as the controller sees it. Positions are at the output: radians for
// joints and the wrist, metres of jaw opening for a gripper; velocities per second.
struct AxisSpec {
  std::string name;
  AxisKind kind = AxisKind::kJoint;
  double max_speed = 0.5;              // output units per second at full command
  double accel = 2.0;                  // ramp, output units per second squared
  std::optional<double> min_position;  // soft limits (none on a continuous axis)
  std::optional<double> max_position;
  double slow_zone = 0.1;     // fraction of the range near a limit where speed tapers to 10 %
  double grip_current_a = 0;  // gripper: closing current that means the jaws met resistance
  double grip_confirm_s = 0.1;
  double hold_duty = 0.15;  // gripper: closing duty that keeps the grip once held
};

}  // namespace scorpion::vehicle::manipulator
