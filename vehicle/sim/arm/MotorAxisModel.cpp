#include "vehicle/sim/arm/MotorAxisModel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scorpion::vehicle::sim::arm {
namespace {

constexpr double kSubstepS = 0.0005;  // well inside the ~15 ms mechanical time constant

}  // namespace

MotorAxisModel::MotorAxisModel(const manipulator::AxisSpec& spec, MotorParams p)
    : spec_(spec), p_(p) {
  const double no_load_motor = p_.bus_v / p_.torque_constant;  // rad/s
  double out_speed = 1.15 * spec_.max_speed;
  if (spec_.kind == manipulator::AxisKind::kGripper) out_speed *= 2 * std::numbers::pi / p_.lead_m;
  gear_ = no_load_motor / out_speed;
  if (spec_.min_position)
    position_ = *spec_.min_position + 0.5 * (*spec_.max_position - *spec_.min_position);
  if (spec_.kind == manipulator::AxisKind::kGripper) position_ = *spec_.max_position * 0.5;
}

double MotorAxisModel::output_per_motor_rad() const {
  const double out = 1.0 / gear_;
  return spec_.kind == manipulator::AxisKind::kGripper ? out * p_.lead_m / (2 * std::numbers::pi)
                                                       : out;
}

double MotorAxisModel::output_velocity() const {
  return omega_ * output_per_motor_rad();
}

// Where the axis stops moving in this direction: the hard stops just past the soft limits,
// and the object in the jaws when closing.
std::optional<double> MotorAxisModel::stop_ahead(double direction) const {
  if (spec_.kind == manipulator::AxisKind::kContinuous || !spec_.min_position) return std::nullopt;
  const double margin = 0.02 * (*spec_.max_position - *spec_.min_position);
  if (direction > 0) return *spec_.max_position + margin;
  double lo = *spec_.min_position - margin;
  if (spec_.kind == manipulator::AxisKind::kGripper) {
    lo = *spec_.min_position;
    if (object_m_) lo = std::max(lo, *object_m_);
  }
  return lo;
}

void MotorAxisModel::step(double duty, double dt_s) {
  duty = std::clamp(std::isfinite(duty) ? duty : 0.0, -1.0, 1.0);
  const double v = duty * p_.bus_v;
  const double k = p_.torque_constant;
  double t = 0;
  while (t < dt_s) {
    const double h = std::min(kSubstepS, dt_s - t);
    t += h;
    double i = (v - k * omega_) / p_.resistance_ohm;
    const double dir =
        omega_ != 0 ? std::copysign(1.0, omega_) : (v != 0 ? std::copysign(1.0, v) : 0);
    const auto stop = dir != 0 ? stop_ahead(dir) : std::nullopt;
    const bool blocked = stop && (dir > 0 ? position_ >= *stop : position_ <= *stop);
    if (blocked) {
      // Stalled against a stop: no motion; current from the voltage alone.
      omega_ = 0;
      position_ = *stop;
      i = v / p_.resistance_ohm;
    } else {
      const double friction = dir * p_.coulomb_nm;
      const double torque = k * i - p_.viscous * omega_ - friction;
      const double next = omega_ + h * torque / p_.rotor_inertia;
      // Coulomb friction holds a motor whose torque does not overcome it.
      omega_ = (std::abs(k * i) < p_.coulomb_nm && std::signbit(next) != std::signbit(omega_))
                   ? 0
                   : next;
      position_ += h * omega_ * output_per_motor_rad();
      if (stop && (dir > 0 ? position_ > *stop : position_ < *stop)) position_ = *stop;
    }
    current_a_ = std::abs(i) + (v != 0 ? p_.no_load_current_a : 0.0);
    const bool gripping = spec_.kind == manipulator::AxisKind::kGripper && object_m_ &&
                          position_ <= *object_m_ + 1e-9 && i < 0;
    // Jaw force through the gearbox and screw: F = T_out * 2 pi * efficiency / lead.
    jaw_force_n_ =
        gripping ? std::abs(k * i) * gear_ * p_.efficiency * 2 * std::numbers::pi / p_.lead_m : 0.0;
  }
}

}  // namespace scorpion::vehicle::sim::arm
