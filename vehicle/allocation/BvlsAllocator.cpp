#include "vehicle/allocation/BvlsAllocator.hpp"

#include <stdexcept>

namespace scorpion::vehicle::allocation {

BvlsAllocator::BvlsAllocator(const Effectiveness& b, PwmMapper mapper,
                             const AllocationLimits& nominal, BvlsConfig config)
    : Allocator(b, std::move(mapper), nominal), config_(config), qp_(config.max_iterations) {
  if (!(config_.relative_regularisation > 0.0 && config_.relative_regularisation < 1.0)) {
    throw std::invalid_argument(
        "BvlsConfig.relative_regularisation: must be within (0, 1) so that the problem has "
        "one answer");
  }
  if (config_.max_iterations < 1) {
    throw std::invalid_argument("BvlsConfig.max_iterations: must be >= 1");
  }
  on_weights_changed();
}

void BvlsAllocator::on_weights_changed() {
  wb_ = weights().asDiagonal() * effectiveness();
  h_ = wb_.transpose() * wb_;
  eps_ = config_.relative_regularisation * h_.diagonal().mean();
  h_.diagonal().array() += eps_;
  qp_.reset();
}

void BvlsAllocator::reset() {
  Allocator::reset();
  qp_.reset();
}

double BvlsAllocator::objective(const ThrustVector& f, const Wrench& tau_desired) const {
  const Wrench r = wb_ * f - weights().cwiseProduct(tau_desired);
  return r.squaredNorm() + eps_ * f.squaredNorm();
}

Allocator::SolveReport BvlsAllocator::solve(const Wrench& tau_desired,
                                            const AllocationLimits& limits, ThrustVector& f) {
  ThrustVector g(size());
  g.noalias() = -(wb_.transpose() * weights().cwiseProduct(tau_desired));
  const BoxQpSolver::Report r = qp_.solve(h_, g, limits.lower, limits.upper, f);
  return {r.iterations,
          r.converged ? AllocationStatus::kOptimal : AllocationStatus::kIterationLimit};
}

}  // namespace scorpion::vehicle::allocation
