#include "vehicle/control/AllocationStage.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace scorpion::vehicle::control {

AllocationStage::AllocationStage(const allocation::ThrusterLayout& layout, double bus_voltage_v)
    : b_(allocation::effectiveness_matrix(layout)) {
  layout.validate();
  const auto table = allocation::T200Table::at_voltage(bus_voltage_v);
  const int n = layout.size();
  lo_.resize(n);
  hi_.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& t = layout.thrusters[static_cast<std::size_t>(i)];
    // A reversed propeller gives its stronger thrust for negative commands.
    hi_[i] = t.enabled ? (t.reversed ? table.max_reverse_n() : table.max_forward_n()) : 0.0;
    lo_[i] = t.enabled ? -(t.reversed ? table.max_forward_n() : table.max_reverse_n()) : 0.0;
  }
  // Axis capacity: each thruster contributes |B_ki| times its weaker direction, which a
  // symmetric layout can deliver on that axis alone without disturbing the others.
  for (int k = 0; k < 6; ++k) {
    for (int i = 0; i < n; ++i) capacity_[k] += std::abs(b_(k, i)) * std::min(hi_[i], -lo_[i]);
  }
  pinv_ = b_.completeOrthogonalDecomposition().pseudoInverse();
}

void AllocationStage::solve(const allocation::Wrench& demand, double /*dt*/, Output& out) {
  out.thrust_n.noalias() = pinv_ * demand;
  for (int i = 0; i < out.thrust_n.size(); ++i) {
    out.thrust_n[i] = std::clamp(out.thrust_n[i], lo_[i], hi_[i]);
  }
  out.achieved.noalias() = b_ * out.thrust_n;
}

}  // namespace scorpion::vehicle::control
