#include "vehicle/allocation/HorizontalCapacity.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace scorpion::vehicle::allocation {

namespace {
constexpr int kBisections = 16;
constexpr double kTolerance = 0.002;  // of each axis's capacity

AllocationLimits without_budget(AllocationLimits l) {
  // The envelope is about thrust; the current budget scales whatever is asked, in any direction.
  l.current_budget_a = std::numeric_limits<double>::infinity();
  return l;
}
}  // namespace

HorizontalCapacity::HorizontalCapacity(const Effectiveness& b, const PwmMapper& mapper,
                                       const AllocationLimits& limits)
    : b_(b), limits_(without_budget(limits)), allocator_(b, mapper, limits_) {
  restart(limits);
  while (step()) {
  }
}

void HorizontalCapacity::restart(const AllocationLimits& limits) {
  limits_ = without_budget(limits);
  const Wrench cap = limits_.axis_capacity(b_);
  upper_bound_n_ = 0;
  for (int i = 0; i < limits_.size(); ++i) {
    upper_bound_n_ += std::max(std::abs(limits_.lower(i)), std::abs(limits_.upper(i)));
  }
  // A disabled axis (capacity 0) still gets a small absolute tolerance.
  for (int j = 0; j < 6; ++j) tolerance_(j) = kTolerance * std::max(cap(j), 1.0);
  next_ = 0;
}

double HorizontalCapacity::angle_of(int k) {
  return 2.0 * std::numbers::pi * static_cast<double>(k) / kDirections;
}

double HorizontalCapacity::solve_direction(int k) {
  const double a = angle_of(k);
  double lo = 0, hi = upper_bound_n_;
  for (int it = 0; it < kBisections; ++it) {
    const double t = 0.5 * (lo + hi);
    Wrench target = Wrench::Zero();
    target(0) = t * std::cos(a);
    target(1) = t * std::sin(a);
    allocator_.reset();
    const AllocationResult& r = allocator_.allocate(target, limits_);
    const Wrench reached = b_ * r.solution_n.head(limits_.size());
    const bool holds = ((reached - target).cwiseAbs().array() <= tolerance_.array()).all();
    (holds ? lo : hi) = t;
  }
  return lo;
}

bool HorizontalCapacity::step() {
  if (next_ >= kDirections) return false;
  force_n_[static_cast<std::size_t>(next_)] = solve_direction(next_);
  ++next_;
  return true;
}

double HorizontalCapacity::along(double angle_rad) const {
  const double turns = angle_rad / (2.0 * std::numbers::pi);
  double pos = (turns - std::floor(turns)) * kDirections;
  const int k = static_cast<int>(pos) % kDirections;
  const double frac = pos - std::floor(pos);
  const double a = force_n_[static_cast<std::size_t>(k)];
  const double b = force_n_[static_cast<std::size_t>((k + 1) % kDirections)];
  return a + frac * (b - a);
}

double HorizontalCapacity::max_n() const {
  double m = 0;
  for (double f : force_n_) m = std::max(m, f);
  return m;
}

}  // namespace scorpion::vehicle::allocation
