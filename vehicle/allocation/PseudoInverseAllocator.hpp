#pragma once

#include "vehicle/allocation/Allocator.hpp"

namespace scorpion::vehicle::allocation {

// Baseline: the minimum-norm exact solution f = B^+ tau_d, then each thrust clipped to its
// bounds (the clipping bends the wrench once anything saturates, and a disabled thruster is
// simply lost, not re-planned).
class PseudoInverseAllocator final : public Allocator {
 public:
  using Pinv = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, core::kMaxThrusters, 6>;

  PseudoInverseAllocator(const Effectiveness& b, PwmMapper mapper, const AllocationLimits& nominal);
  [[nodiscard]] const Pinv& pseudo_inverse() const { return pinv_; }

 protected:
  SolveReport solve(const Wrench& tau_desired, const AllocationLimits& limits,
                    ThrustVector& f) override;

 private:
  Pinv pinv_;
};

}  // namespace scorpion::vehicle::allocation
