#include "vehicle/manipulator/hw/Bts7960.hpp"

#include <algorithm>
#include <cmath>

namespace scorpion::vehicle::manipulator::hw {

Bts7960::Bts7960(Lines lines, double amps_per_volt)
    : lines_(lines), amps_per_volt_(amps_per_volt) {}

std::error_code Bts7960::drive(double duty) {
  if (!std::isfinite(duty)) duty = 0;
  duty = std::clamp(duty, -1.0, 1.0);
  if (duty == 0) return stop();
  PwmOutput* active = duty > 0 ? lines_.forward : lines_.reverse;
  PwmOutput* idle = duty > 0 ? lines_.reverse : lines_.forward;
  // Never both sides at once: that shorts the bridge's half through its low sides.
  if (auto ec = idle->set_duty(0)) return ec;
  if (!enabled_) {
    if (auto ec = lines_.enable->set(true)) return ec;
    enabled_ = true;
  }
  return active->set_duty(std::abs(duty));
}

std::error_code Bts7960::stop() {
  std::error_code first;
  for (PwmOutput* p : {lines_.forward, lines_.reverse}) {
    if (auto ec = p->set_duty(0); ec && !first) first = ec;
  }
  if (auto ec = lines_.enable->set(false); ec && !first) first = ec;
  enabled_ = false;
  return first;
}

std::error_code Bts7960::read_current(double& amps) {
  if (lines_.current_sense == nullptr) return std::make_error_code(std::errc::not_supported);
  double v = 0;
  if (auto ec = lines_.current_sense->read_volts(v)) return ec;
  amps = v * amps_per_volt_;
  return {};
}

}  // namespace scorpion::vehicle::manipulator::hw
