#include "vehicle/allocation/Allocator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace scorpion::vehicle::allocation {

namespace {

// The current-budget search stops this close below the budget, when the scale is known to
// 1e-5 (0.4 mN of a 36 N thrust, far below one PWM step), or after this many steps.
constexpr double kBudgetToleranceA = 1e-3;
constexpr double kBudgetScaleResolution = 1e-5;
constexpr int kBudgetSteps = 40;

double angle_between(const Wrench& a, const Wrench& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (na == 0.0 || nb == 0.0) {
    return 0.0;
  }
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

}  // namespace

Allocator::Allocator(const Effectiveness& b, PwmMapper mapper, const AllocationLimits& nominal)
    : b_(b), w_(Wrench::Ones()), mapper_(std::move(mapper)) {
  if (b_.cols() < 1 || b_.cols() > core::kMaxThrusters || !b_.allFinite()) {
    throw std::invalid_argument("allocator: the effectiveness matrix must be finite with 1-" +
                                std::to_string(core::kMaxThrusters) + " columns");
  }
  if (mapper_.size() != size() || nominal.size() != size() || !nominal.valid()) {
    throw std::invalid_argument("allocator: the PWM mapper (" + std::to_string(mapper_.size()) +
                                ") and the nominal limits (" + std::to_string(nominal.size()) +
                                ") must be valid and cover the " + std::to_string(size()) +
                                " thrusters of the effectiveness matrix");
  }
  const Wrench capacity = nominal.axis_capacity(b_);
  for (int j = 0; j < 6; ++j) {
    if (!(capacity(j) > 0.0)) {
      throw std::invalid_argument("allocator: axis " + std::to_string(j) +
                                  " (X Y Z K M N) has no capacity in both directions with the "
                                  "nominal limits; set the weights explicitly or fix the layout");
    }
    w_(j) = 1.0 / capacity(j);
  }
}

void Allocator::set_weights(const Wrench& w) {
  for (int j = 0; j < 6; ++j) {
    if (!std::isfinite(w(j)) || !(w(j) > 0.0)) {
      throw std::invalid_argument("allocator weights: axis " + std::to_string(j) +
                                  " must be finite and > 0");
    }
  }
  w_ = w;
  on_weights_changed();
}

double Allocator::running_current(const ThrustVector& f) const {
  double total = 0.0;
  for (int i = 0; i < size(); ++i) {
    total += mapper_.running_current_a(i, f(i));
  }
  return total;
}

double Allocator::budget_scale(const ThrustVector& f, double budget_a, double over_at_one) const {
  // Illinois regula falsi on h(s) = current(s f) - budget, keeping h(s_ok) <= 0 < h(s_over):
  // the current at s_ok is always within the budget. Scaling toward zero stays within the
  // hard bounds (they contain 0) and keeps the wrench's direction.
  double s_ok = 0.0;
  double h_ok = running_current(0.0 * f) - budget_a;
  if (h_ok > 0.0) {
    return 0.0;  // even neutral draws too much: stop everything
  }
  double s_over = 1.0;
  double h_over = over_at_one;
  int side = 0;
  for (int k = 0; k < kBudgetSteps && s_over - s_ok > kBudgetScaleResolution; ++k) {
    double s = (s_ok * h_over - s_over * h_ok) / (h_over - h_ok);
    if (!(s > s_ok && s < s_over)) {
      s = 0.5 * (s_ok + s_over);
    }
    const double h = running_current(s * f) - budget_a;
    if (h > 0.0) {
      s_over = s;
      h_over = h;
      if (side == 1) {
        h_ok *= 0.5;
      }
      side = 1;
    } else {
      s_ok = s;
      h_ok = h;
      if (h >= -kBudgetToleranceA) {
        break;
      }
      if (side == -1) {
        h_over *= 0.5;
      }
      side = -1;
    }
  }
  return s_ok;
}

AllocationResult Allocator::allocate(const Wrench& tau_desired, const AllocationLimits& limits) {
  AllocationResult r;
  const int n = size();
  r.thruster_count = n;
  r.tau_desired = tau_desired;
  r.solution_n.setZero(n);
  r.command_n.setZero(n);
  r.thrust_n.setZero(n);
  r.pwm_us.setZero(n);
  r.current_a.setZero(n);

  const bool usable = limits.size() == n && limits.valid();
  if (!usable || !tau_desired.allFinite()) {
    r.status = AllocationStatus::kInvalidInput;
    if (usable) {
      r.solution_n = r.solution_n.cwiseMax(limits.lower).cwiseMin(limits.upper);
    }
  } else {
    const SolveReport report = solve(tau_desired, limits, r.solution_n);
    r.iterations = report.iterations;
    r.status = report.status;
    // Every allocator answers within the limits, whatever its own method.
    r.solution_n = r.solution_n.cwiseMax(limits.lower).cwiseMin(limits.upper);
    for (int i = 0; i < n; ++i) {
      const double lo = limits.lower(i);
      const double hi = limits.upper(i);
      const double f = r.solution_n(i);
      const double tol = 1e-9 * (1.0 + std::max(std::abs(lo), std::abs(hi)));
      r.saturated[static_cast<std::size_t>(i)] = hi > lo && (f <= lo + tol || f >= hi - tol);
    }
  }

  ThrustVector f = r.solution_n;
  if (usable && std::isfinite(limits.current_budget_a)) {
    const double over = running_current(f) - limits.current_budget_a;
    if (over > 0.0) {
      r.current_scale = budget_scale(r.solution_n, limits.current_budget_a, over);
      r.current_limited = true;
      f = r.current_scale * r.solution_n;
    }
  }

  r.command_n = f;
  for (int i = 0; i < n; ++i) {
    const PwmMapper::Output out = mapper_.map(i, f(i));
    r.pwm_us(i) = out.pwm_us;
    r.thrust_n(i) = out.thrust_n;
    r.current_a(i) = out.current_a;
    r.total_current_a += out.current_a;
  }
  r.tau_achieved.noalias() = b_ * r.thrust_n;
  const Wrench wd = w_.cwiseProduct(tau_desired);
  const Wrench wa = w_.cwiseProduct(r.tau_achieved);
  r.weighted_error = r.status == AllocationStatus::kInvalidInput ? 0.0 : (wa - wd).norm();
  r.angle_rad = r.status == AllocationStatus::kInvalidInput ? 0.0 : angle_between(wd, wa);
  return r;
}

}  // namespace scorpion::vehicle::allocation
