#pragma once

#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/allocation/T200Table.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"

namespace scorpion::vehicle::control {

// The control loop's view of allocation: the thrusters' limits at the bus voltage, the
// capacity of each axis, and one solve per cycle (wrench demand -> thrusts + achieved wrench).
class AllocationStage {
 public:
  struct Output {
    allocation::ThrustVector thrust_n;
    allocation::Wrench achieved = allocation::Wrench::Zero();
  };

  AllocationStage(const allocation::ThrusterLayout& layout, double bus_voltage_v);

  void solve(const allocation::Wrench& demand, double dt, Output& out);
  // The largest pure force/torque on each axis that every thruster can deliver.
  [[nodiscard]] const allocation::Wrench& axis_capacity() const { return capacity_; }
  [[nodiscard]] double upper_limit(int i) const { return hi_[i]; }
  [[nodiscard]] double lower_limit(int i) const { return lo_[i]; }
  [[nodiscard]] const allocation::Effectiveness& effectiveness() const { return b_; }

 private:
  allocation::Effectiveness b_;
  allocation::ThrustVector lo_, hi_;
  allocation::Wrench capacity_ = allocation::Wrench::Zero();
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, core::kMaxThrusters, 6> pinv_;
};

}  // namespace scorpion::vehicle::control
