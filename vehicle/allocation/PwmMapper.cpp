#include "vehicle/allocation/PwmMapper.hpp"

#include <cmath>
#include <stdexcept>

namespace scorpion::vehicle::allocation {

namespace {
constexpr double kNeutralUs = 1500.0;
}  // namespace

PwmMapper::PwmMapper(T200Table table, const ThrusterLayout& layout, PwmMapperConfig config)
    : table_(std::move(table)), config_(config), count_(layout.size()) {
  layout.validate();
  if (!(config_.quantum_us >= 0.0 && config_.quantum_us <= 50.0)) {
    throw std::invalid_argument("PwmMapperConfig.quantum_us: must be within 0-50 us");
  }
  if (!(config_.release_fraction >= 0.0 && config_.release_fraction <= 1.0)) {
    throw std::invalid_argument("PwmMapperConfig.release_fraction: must be within 0-1");
  }
  for (int i = 0; i < count_; ++i) {
    reversed_[static_cast<std::size_t>(i)] = layout.thrusters[static_cast<std::size_t>(i)].reversed;
  }
  // The first non-zero measurement on each side of neutral: the weakest thrust the motor
  // is known to hold once it turns.
  const auto& rows = table_.rows();
  for (const auto& r : rows) {
    if (r.pwm_us > kNeutralUs && r.thrust_n > 0.0) {
      start_forward_n_ = r.thrust_n;
      break;
    }
  }
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
    if (it->pwm_us < kNeutralUs && it->thrust_n < 0.0) {
      start_reverse_n_ = -it->thrust_n;
      break;
    }
  }
  if (start_forward_n_ <= 0.0 || start_reverse_n_ <= 0.0) {
    throw std::invalid_argument("PwmMapper: the T200 table at " + std::to_string(table_.voltage()) +
                                " V has no forward or no reverse thrust");
  }
}

double PwmMapper::start_thrust_n(int i, double thrust_n) const {
  const double table_thrust = reversed(i) ? -thrust_n : thrust_n;
  return table_thrust >= 0.0 ? start_forward_n_ : start_reverse_n_;
}

double PwmMapper::command_pwm(int i, double thrust_n) const {
  double pwm = table_.pwm_for_thrust(reversed(i) ? -thrust_n : thrust_n);
  if (config_.quantum_us > 0.0) {
    pwm = kNeutralUs + config_.quantum_us * std::round((pwm - kNeutralUs) / config_.quantum_us);
  }
  return pwm;
}

double PwmMapper::running_current_a(int i, double thrust_n) const {
  return table_.current_at_pwm(command_pwm(i, thrust_n));
}

PwmMapper::Output PwmMapper::map_running(int i, double thrust_n) const {
  const double pwm = command_pwm(i, thrust_n);
  const double delivered = table_.thrust_at_pwm(pwm);
  return {pwm, reversed(i) ? -delivered : delivered, table_.current_at_pwm(pwm)};
}

PwmMapper::Output PwmMapper::map(int i, double thrust_n) {
  auto& on = running_[static_cast<std::size_t>(i)];
  const double start = start_thrust_n(i, thrust_n);
  const double magnitude = std::abs(thrust_n);
  on = magnitude > 0.0 && magnitude >= (on ? config_.release_fraction * start : start);
  if (!on) {
    return {kNeutralUs, 0.0, table_.current_at_pwm(kNeutralUs)};
  }
  return map_running(i, thrust_n);
}

}  // namespace scorpion::vehicle::allocation
