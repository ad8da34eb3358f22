#include "vehicle/manipulator/ManipulatorLayouts.hpp"

namespace scorpion::vehicle::manipulator {
namespace {

AxisSpec axis(const char* name, AxisKind kind, double max_speed, double accel) {
  AxisSpec a;
  a.name = name;
  a.kind = kind;
  a.max_speed = max_speed;
  a.accel = accel;
  return a;
}

AxisSpec limited(AxisSpec a, double lo, double hi) {
  a.min_position = lo;
  a.max_position = hi;
  return a;
}

AxisSpec gripper(double max_speed, double accel, double max_open_m, double grip_current_a) {
  AxisSpec a = limited(axis("gripper", AxisKind::kGripper, max_speed, accel), 0.0, max_open_m);
  a.grip_current_a = grip_current_a;
  return a;
}

}  // namespace

std::vector<AxisSpec> stinger_axes() {
  return {limited(axis("shoulder", AxisKind::kJoint, 0.6, 2.0), -1.2, 1.2),
          limited(axis("elbow", AxisKind::kJoint, 0.8, 2.5), -2.0, 2.0),
          axis("wrist", AxisKind::kContinuous, 3.0, 8.0),
          // A 2 mm-lead screw: jaws from closed to 80 mm open.
          gripper(0.02, 0.2, 0.08, 2.5)};
}

std::vector<AxisSpec> pincer_axes() {
  return {gripper(0.03, 0.3, 0.06, 2.0)};
}

}  // namespace scorpion::vehicle::manipulator
