#pragma once

#include <vector>

#include "vehicle/manipulator/AxisSpec.hpp"

namespace scorpion::vehicle::manipulator {

// The HyDRA Scorpion's two manipulators (12 V planetary DC motors on BTS7960 drivers):
// Stinger, a 4-DoF arm (shoulder, elbow, the coaxial wrist that turns without limit, and a
// lead-screw gripper), and Pincer, a single-motor gripper. Limits and speeds are estimates for
// the simulator and a starting point for a real arm's configuration.
[[nodiscard]] std::vector<AxisSpec> stinger_axes();
[[nodiscard]] std::vector<AxisSpec> pincer_axes();

}  // namespace scorpion::vehicle::manipulator
