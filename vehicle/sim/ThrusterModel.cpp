#include "vehicle/sim/ThrusterModel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::sim {

namespace {

constexpr double kTableMinV = 10.0;
constexpr double kTableMaxV = 20.0;
constexpr int kTableSteps = 10;  // 1 V apart

double lerp(double a, double b, double w) {
  return a + w * (b - a);
}

}  // namespace

void ThrusterModelConfig::validate() const {
  auto fail = [](const std::string& field, double v, const std::string& allowed) {
    throw std::invalid_argument("thruster model: " + field + " = " + std::to_string(v) +
                                " is not allowed (" + allowed + ")");
  };
  if (!(time_constant_s >= 0 && time_constant_s <= 5)) {
    fail("time_constant_s", time_constant_s, "0 to 5 s");
  }
  if (!(supply_voltage_v >= kTableMinV && supply_voltage_v <= kTableMaxV)) {
    fail("supply_voltage_v", supply_voltage_v, "10 to 20 V, the range of the T200 tables");
  }
  if (!(source_resistance_ohm >= 0 && source_resistance_ohm <= 1)) {
    fail("source_resistance_ohm", source_resistance_ohm, "0 to 1 ohm");
  }
}

ThrusterModel::ThrusterModel(const allocation::ThrusterLayout& layout,
                             const ThrusterModelConfig& config)
    : config_(config), bus_voltage_v_(config.supply_voltage_v) {
  layout.validate();
  config_.validate();
  for (const auto& t : layout.thrusters) thrusters_.push_back({t.reversed, t.enabled, false});
  for (int k = 0; k <= kTableSteps; ++k) {
    const double v = kTableMinV + (kTableMaxV - kTableMinV) * k / kTableSteps;
    Sample s{allocation::T200Table::at_voltage(v), 0, 0, 0, 0};
    s.max_forward_n = s.table.max_forward_n();
    s.max_reverse_n = s.table.max_reverse_n();
    s.dead_forward_n = std::numeric_limits<double>::infinity();
    s.dead_reverse_n = std::numeric_limits<double>::infinity();
    for (const auto& row : s.table.rows()) {
      if (row.thrust_n > 0) s.dead_forward_n = std::min(s.dead_forward_n, row.thrust_n);
      if (row.thrust_n < 0) s.dead_reverse_n = std::min(s.dead_reverse_n, -row.thrust_n);
    }
    if (!(s.max_forward_n > 0 && s.max_reverse_n > 0 && std::isfinite(s.dead_forward_n) &&
          std::isfinite(s.dead_reverse_n))) {
      throw std::invalid_argument("thruster model: the T200 table at " + std::to_string(v) +
                                  " V has no forward or no reverse thrust");
    }
    samples_.push_back(std::move(s));
  }
  commanded_ = allocation::ThrustVector::Zero(size());
  delivered_ = allocation::ThrustVector::Zero(size());
}

ThrusterModel::Bracket ThrusterModel::bracket(double volts) const {
  const double v = std::clamp(volts, kTableMinV, kTableMaxV);
  const double x = (v - kTableMinV) / (kTableMaxV - kTableMinV) * kTableSteps;
  const int i = std::min(static_cast<int>(x), kTableSteps - 1);
  return {&samples_[static_cast<std::size_t>(i)], &samples_[static_cast<std::size_t>(i) + 1],
          x - i};
}

double ThrusterModel::shape(double prop_n, const Bracket& b) {
  const double w = b.w;
  if (prop_n > 0) {
    if (prop_n < lerp(b.lo->dead_forward_n, b.hi->dead_forward_n, w)) return 0;
    return std::min(prop_n, lerp(b.lo->max_forward_n, b.hi->max_forward_n, w));
  }
  if (prop_n < 0) {
    if (-prop_n < lerp(b.lo->dead_reverse_n, b.hi->dead_reverse_n, w)) return 0;
    return std::max(prop_n, -lerp(b.lo->max_reverse_n, b.hi->max_reverse_n, w));
  }
  return 0;
}

double ThrusterModel::positive_limit_n(int i) const {
  const auto& m = thrusters_[static_cast<std::size_t>(i)];
  if (!m.running()) return 0;
  const Bracket b = bracket(bus_voltage_v_);
  return m.reversed ? lerp(b.lo->max_reverse_n, b.hi->max_reverse_n, b.w)
                    : lerp(b.lo->max_forward_n, b.hi->max_forward_n, b.w);
}

double ThrusterModel::negative_limit_n(int i) const {
  const auto& m = thrusters_[static_cast<std::size_t>(i)];
  if (!m.running()) return 0;
  const Bracket b = bracket(bus_voltage_v_);
  return m.reversed ? lerp(b.lo->max_forward_n, b.hi->max_forward_n, b.w)
                    : lerp(b.lo->max_reverse_n, b.hi->max_reverse_n, b.w);
}

double ThrusterModel::current_a(int i, double f, double v) const {
  const auto& m = thrusters_[static_cast<std::size_t>(i)];
  if (!m.running() || f == 0) return 0;
  const double prop = m.reversed ? -f : f;
  const Bracket b = bracket(v);
  return lerp(b.lo->table.current_for_thrust(prop), b.hi->table.current_for_thrust(prop), b.w);
}

std::error_code ThrusterModel::set_commands(const allocation::ThrustVector& commanded_n) {
  if (commanded_n.size() != size() || !commanded_n.allFinite()) {
    set_neutral();
    return std::make_error_code(std::errc::invalid_argument);
  }
  commanded_ = commanded_n;
  return {};
}

bool ThrusterModel::set_failed(int i, bool dead) {
  if (i < 0 || i >= size()) return false;
  thrusters_[static_cast<std::size_t>(i)].failed = dead;
  return true;
}

bool ThrusterModel::failed(int i) const {
  return i >= 0 && i < size() && thrusters_[static_cast<std::size_t>(i)].failed;
}

bool ThrusterModel::set_efficiency(int i, double fraction) {
  if (i < 0 || i >= size() || !(fraction >= 0 && fraction <= 1)) return false;
  thrusters_[static_cast<std::size_t>(i)].efficiency = fraction;
  return true;
}

double ThrusterModel::efficiency(int i) const {
  return i >= 0 && i < size() ? thrusters_[static_cast<std::size_t>(i)].efficiency : 0.0;
}

bool ThrusterModel::set_supply_sag_v(double sag_v) {
  if (!(sag_v >= 0 && sag_v <= 6)) return false;
  supply_sag_v_ = sag_v;
  return true;
}

bool ThrusterModel::set_extra_load_a(double extra_a) {
  if (!(extra_a >= 0 && extra_a <= 200)) return false;
  extra_load_a_ = extra_a;
  return true;
}

void ThrusterModel::set_neutral() {
  commanded_.setZero();
}

void ThrusterModel::step(double dt) {
  // The limits use the bus voltage of the previous step: a 1 ms delay in the sag loop.
  const Bracket b = bracket(bus_voltage_v_);
  const double alpha =
      config_.time_constant_s > 0 ? 1 - std::exp(-dt / config_.time_constant_s) : 1;
  double current = extra_load_a_;
  for (int i = 0; i < size(); ++i) {
    const auto& m = thrusters_[static_cast<std::size_t>(i)];
    if (!m.running()) {
      delivered_[i] = 0;
      continue;
    }
    const double sign = m.reversed ? -1.0 : 1.0;
    const double target = m.efficiency * sign * shape(sign * commanded_[i], b);
    double f = delivered_[i] + alpha * (target - delivered_[i]);
    // A sagging bus lowers the ceiling even for thrust already being delivered.
    f = sign * std::clamp(sign * f, -lerp(b.lo->max_reverse_n, b.hi->max_reverse_n, b.w),
                          lerp(b.lo->max_forward_n, b.hi->max_forward_n, b.w));
    delivered_[i] = f;
    current += current_a(i, f, bus_voltage_v_);
  }
  bus_current_a_ = current;
  bus_voltage_v_ =
      config_.supply_voltage_v - supply_sag_v_ - config_.source_resistance_ohm * current;
}

}  // namespace scorpion::vehicle::sim
