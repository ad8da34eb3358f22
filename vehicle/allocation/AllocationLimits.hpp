#pragma once

#include <limits>

#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/allocation/T200Table.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"

namespace scorpion::vehicle::allocation {

// What each thruster may do in one cycle: hull-force bounds along its axis (N) and the
// total current the thrusters may draw together (A). Plain data with a validate step.
struct AllocationLimits {
  ThrustVector lower;
  ThrustVector upper;
  double current_budget_a = std::numeric_limits<double>::infinity();

  // Bounds from the T200 table at the supply voltage: forward/reverse limits swap for a
  // reversed propeller, a disabled thruster gets [0, 0]. Throws std::invalid_argument
  // naming the field when the layout or the budget is unusable.
  static AllocationLimits from_layout(
      const ThrusterLayout& layout, const T200Table& table,
      double current_budget_a = std::numeric_limits<double>::infinity());

  [[nodiscard]] int size() const { return static_cast<int>(lower.size()); }
  // True when the sizes agree, every bound is finite with lower <= upper and the budget >= 0.
  [[nodiscard]] bool valid() const;

  // These limits narrowed to within rate * dt of the previous command f_prev (the last
  // AllocationResult::command_n). Where the window misses the bounds, the bounds win: a
  // thruster that was just disabled goes to 0 at once.
  [[nodiscard]] AllocationLimits slewed(const ThrustVector& f_prev, double rate_n_per_s,
                                        double dt_s) const;
  // Thruster i must stay off.
  void disable(int i);

  // The largest |tau_j| that axis j reaches in both directions within these bounds, summing
  // each thruster's contribution to that axis alone.
  [[nodiscard]] Wrench axis_capacity(const Effectiveness& b) const;
};

}  // namespace scorpion::vehicle::allocation
