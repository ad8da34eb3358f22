#include "vehicle/manipulator/ContinuousAngle.hpp"

#include <cmath>
#include <numbers>

namespace scorpion::vehicle::manipulator {

double ContinuousAngle::update(double wrapped_rad) {
  if (!have_) {
    have_ = true;
    angle_ = last_ = wrapped_rad;
    return angle_;
  }
  // The shortest step between readings: the wrist never turns half a turn between samples.
  double d = wrapped_rad - last_;
  d = std::remainder(d, 2 * std::numbers::pi);
  angle_ += d;
  last_ = wrapped_rad;
  return angle_;
}

int ContinuousAngle::turns() const {
  return static_cast<int>(std::trunc(angle_ / (2 * std::numbers::pi)));
}

}  // namespace scorpion::vehicle::manipulator
