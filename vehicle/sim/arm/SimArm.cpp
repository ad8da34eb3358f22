#include "vehicle/sim/arm/SimArm.hpp"

#include <cmath>
#include <numbers>

namespace scorpion::vehicle::sim::arm {

SimArm::SimArm(const std::vector<manipulator::AxisSpec>& axes, MotorParams p) : specs_(axes) {
  for (const auto& a : axes) axes_.emplace_back(a, p);
}

void SimArm::step(const std::vector<double>& duties, double dt_s) {
  for (std::size_t i = 0; i < axes_.size(); ++i)
    axes_[i].step(i < duties.size() ? duties[i] : 0.0, dt_s);
}

std::vector<manipulator::AxisFeedback> SimArm::feedback() const {
  std::vector<manipulator::AxisFeedback> fb;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    double pos = axes_[i].position();
    if (specs_[i].kind == manipulator::AxisKind::kContinuous) {
      pos = std::remainder(pos, 2 * std::numbers::pi);  // an absolute encoder wraps
    }
    fb.push_back({pos, axes_[i].current_a()});
  }
  return fb;
}

void SimArm::set_object(std::optional<double> width_m) {
  for (std::size_t i = axes_.size(); i-- > 0;) {
    if (specs_[i].kind == manipulator::AxisKind::kGripper) {
      axes_[i].set_object(width_m);
      return;
    }
  }
}

}  // namespace scorpion::vehicle::sim::arm
