#pragma once

#include <optional>
#include <vector>

#include "vehicle/manipulator/AxisController.hpp"
#include "vehicle/sim/arm/MotorAxisModel.hpp"

namespace scorpion::vehicle::sim::arm {

// A simulated manipulator: one motor model per axis, reporting what the real arm's sensors
// would (joint angles, the wrist's encoder wrapped to (-pi, pi], jaw opening, motor currents).
class SimArm {
 public:
  explicit SimArm(const std::vector<manipulator::AxisSpec>& axes, MotorParams p = {});

  void step(const std::vector<double>& duties, double dt_s);
  [[nodiscard]] std::vector<manipulator::AxisFeedback> feedback() const;
  // An object between the jaws of the gripper axis (the last gripper in the list).
  void set_object(std::optional<double> width_m);
  [[nodiscard]] const MotorAxisModel& axis(std::size_t i) const { return axes_[i]; }
  [[nodiscard]] MotorAxisModel& axis(std::size_t i) { return axes_[i]; }

 private:
  std::vector<manipulator::AxisSpec> specs_;
  std::vector<MotorAxisModel> axes_;
};

}  // namespace scorpion::vehicle::sim::arm
