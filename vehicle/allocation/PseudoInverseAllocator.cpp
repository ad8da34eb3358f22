#include "vehicle/allocation/PseudoInverseAllocator.hpp"

#include <Eigen/QR>

namespace scorpion::vehicle::allocation {

PseudoInverseAllocator::PseudoInverseAllocator(const Effectiveness& b, PwmMapper mapper,
                                               const AllocationLimits& nominal)
    : Allocator(b, std::move(mapper), nominal) {
  // Built once at start-up, so the SVD's heap use is harmless here.
  const Eigen::MatrixXd dense = b;
  pinv_ = dense.completeOrthogonalDecomposition().pseudoInverse();
}

Allocator::SolveReport PseudoInverseAllocator::solve(const Wrench& tau_desired,
                                                     const AllocationLimits& limits,
                                                     ThrustVector& f) {
  f.noalias() = pinv_ * tau_desired;
  f = f.cwiseMax(limits.lower).cwiseMin(limits.upper);
  return {0, AllocationStatus::kOptimal};
}

}  // namespace scorpion::vehicle::allocation
