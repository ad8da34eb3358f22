#include "vehicle/control/Pid.hpp"

#include <algorithm>
#include <cmath>

namespace scorpion::vehicle::control {

double Pid::update(double error, double measured_rate, double dt, double feed_forward) {
  integral_ += g_.ki * error * dt;
  if (g_.integral_limit > 0)
    integral_ = std::clamp(integral_, -g_.integral_limit, g_.integral_limit);
  double out = g_.kp * error + integral_ - g_.kd * measured_rate + feed_forward;
  if (g_.output_limit > 0) out = std::clamp(out, -g_.output_limit, g_.output_limit);
  if (!std::isfinite(out)) {
    integral_ = 0;
    out = 0;
  }
  last_output_ = out;
  return out;
}

void Pid::back_calculate(double achieved_output, double dt) {
  if (g_.back_calc <= 0) return;
  integral_ += g_.back_calc * (achieved_output - last_output_) * dt;
  if (g_.integral_limit > 0)
    integral_ = std::clamp(integral_, -g_.integral_limit, g_.integral_limit);
}

}  // namespace scorpion::vehicle::control
