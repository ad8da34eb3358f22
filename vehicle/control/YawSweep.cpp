#include "vehicle/control/YawSweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vehicle/core/Euler.hpp"

namespace scorpion::vehicle::control {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

bool YawSweep::start(const YawSweepConfig& config, double heading_rad) {
  if (!(std::abs(config.rate_rad_s) >= 0.5 * kDeg && std::abs(config.rate_rad_s) <= 30 * kDeg) ||
      !(config.step_rad >= 1 * kDeg && config.step_rad <= 90 * kDeg) ||
      !std::isfinite(heading_rad)) {
    return false;
  }
  config_ = config;
  state_ = State::kRunning;
  last_heading_ = heading_rad;
  start_heading_ = heading_rad;
  turned_ = 0;
  setpoint_ = 0;
  setpoint_rate_ = 0;
  frames_ = 1;  // the first frame, where it starts
  reason_ = {};
  return true;
}

void YawSweep::abort(std::string_view reason) {
  if (state_ != State::kRunning) return;
  state_ = State::kAborted;
  reason_ = reason;
  setpoint_rate_ = 0;
}

int YawSweep::frame_count() const {
  return static_cast<int>(std::ceil(2 * std::numbers::pi / config_.step_rad - 1e-9));
}

double YawSweep::total_rad() const {
  return (frame_count() - 1) * config_.step_rad;
}

double YawSweep::progress() const {
  return std::clamp(turned_ / total_rad(), 0.0, 1.0);
}

double YawSweep::update(double heading_rad, double dt) {
  if (state_ != State::kRunning) {
    setpoint_rate_ = 0;
    return heading_rad;
  }
  const double sign = config_.rate_rad_s >= 0 ? 1.0 : -1.0;
  // Measured turn in the sweep's direction (unwrapped; turning back counts back).
  turned_ += sign * core::wrap_pi(heading_rad - last_heading_);
  last_heading_ = heading_rad;
  while (frames_ < frame_count() && turned_ >= frames_ * config_.step_rad) ++frames_;
  if (turned_ >= total_rad()) {
    state_ = State::kDone;
    setpoint_rate_ = 0;
    return core::wrap_pi(start_heading_ + sign * total_rad());
  }
  // The setpoint moves at the rate, but never more than a step ahead of the vehicle; it ends a
  // degree past the last frame, so a vehicle closing in on it slowly still gets there.
  const double before = setpoint_;
  setpoint_ = std::min({setpoint_ + std::abs(config_.rate_rad_s) * std::max(dt, 0.0),
                        turned_ + config_.step_rad, total_rad() + kDeg});
  setpoint_rate_ = dt > 0 ? sign * (setpoint_ - before) / dt : 0.0;
  return core::wrap_pi(start_heading_ + sign * setpoint_);
}

std::string_view to_string(YawSweep::State s) {
  switch (s) {
    case YawSweep::State::kIdle:
      return "idle";
    case YawSweep::State::kRunning:
      return "running";
    case YawSweep::State::kDone:
      return "done";
    case YawSweep::State::kAborted:
      return "aborted";
  }
  return "idle";
}

}  // namespace scorpion::vehicle::control
