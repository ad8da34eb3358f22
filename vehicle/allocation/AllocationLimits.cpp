#include "vehicle/allocation/AllocationLimits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace scorpion::vehicle::allocation {

AllocationLimits AllocationLimits::from_layout(const ThrusterLayout& layout, const T200Table& table,
                                               double current_budget_a) {
  layout.validate();
  if (!(current_budget_a >= 0.0)) {
    throw std::invalid_argument("current_budget_a: must be >= 0 A (infinity for no budget)");
  }
  AllocationLimits l;
  l.lower.resize(layout.size());
  l.upper.resize(layout.size());
  l.current_budget_a = current_budget_a;
  const double forward = table.max_forward_n();
  const double reverse = table.max_reverse_n();
  for (int i = 0; i < layout.size(); ++i) {
    const auto& t = layout.thrusters[static_cast<std::size_t>(i)];
    l.lower(i) = t.reversed ? -forward : -reverse;
    l.upper(i) = t.reversed ? reverse : forward;
    if (!t.enabled) {
      l.disable(i);
    }
  }
  return l;
}

bool AllocationLimits::valid() const {
  if (lower.size() != upper.size() || lower.size() == 0 || std::isnan(current_budget_a) ||
      current_budget_a < 0.0) {
    return false;
  }
  for (int i = 0; i < size(); ++i) {
    if (!std::isfinite(lower(i)) || !std::isfinite(upper(i)) || lower(i) > upper(i)) {
      return false;
    }
  }
  return true;
}

AllocationLimits AllocationLimits::slewed(const ThrustVector& f_prev, double rate_n_per_s,
                                          double dt_s) const {
  AllocationLimits out = *this;
  if (f_prev.size() != size() || !(rate_n_per_s >= 0.0) || !(dt_s >= 0.0)) {
    return out;
  }
  const double step = rate_n_per_s * dt_s;
  for (int i = 0; i < size(); ++i) {
    const double lo = std::max(lower(i), f_prev(i) - step);
    const double hi = std::min(upper(i), f_prev(i) + step);
    if (lo <= hi) {
      out.lower(i) = lo;
      out.upper(i) = hi;
    } else {
      // The window lies wholly outside the bounds: stop at the bound nearest to it.
      const double nearest = f_prev(i) > upper(i) ? upper(i) : lower(i);
      out.lower(i) = nearest;
      out.upper(i) = nearest;
    }
  }
  return out;
}

void AllocationLimits::disable(int i) {
  lower(i) = 0.0;
  upper(i) = 0.0;
}

Wrench AllocationLimits::axis_capacity(const Effectiveness& b) const {
  Wrench cap = Wrench::Zero();
  if (b.cols() != size()) {
    return cap;
  }
  for (int j = 0; j < 6; ++j) {
    double positive = 0.0;
    double negative = 0.0;
    for (int i = 0; i < size(); ++i) {
      const double a = b(j, i) * lower(i);
      const double c = b(j, i) * upper(i);
      positive += std::max(a, c);
      negative -= std::min(a, c);
    }
    cap(j) = std::min(positive, negative);
  }
  return cap;
}

}  // namespace scorpion::vehicle::allocation
