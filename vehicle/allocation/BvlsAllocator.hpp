#pragma once

#include "vehicle/allocation/Allocator.hpp"
#include "vehicle/allocation/BoxQpSolver.hpp"

namespace scorpion::vehicle::allocation {

struct BvlsConfig {
  // eps relative to the mean diagonal of B'W'WB: small enough to leave the wrench alone,
  // large enough to pick one answer (the smallest thrusts) among equally good ones.
  double relative_regularisation = 1e-4;
  int max_iterations = 50;
};

// The constrained allocation: min ||W (B f - tau_d)||^2 + eps ||f||^2 with lo <= f <= hi,
// solved exactly by BoxQpSolver on the normal equations (a bounded-variable least-squares
// problem; H = B'W'WB + eps I is positive definite, so the optimum is unique). Disabled or
// slew-pinned thrusters are fixed variables and the others re-plan around them.
class BvlsAllocator final : public Allocator {
 public:
  BvlsAllocator(const Effectiveness& b, PwmMapper mapper, const AllocationLimits& nominal,
                BvlsConfig config = {});

  void reset() override;
  [[nodiscard]] const BvlsConfig& config() const { return config_; }
  // The absolute eps in use (it follows the weights).
  [[nodiscard]] double epsilon() const { return eps_; }
  // H = B'W'WB + eps I: the KKT conditions are H f - B'W'W tau_d = multipliers of the bounds.
  [[nodiscard]] const BoxQpSolver::Matrix& hessian() const { return h_; }
  [[nodiscard]] double objective(const ThrustVector& f, const Wrench& tau_desired) const;

 protected:
  SolveReport solve(const Wrench& tau_desired, const AllocationLimits& limits,
                    ThrustVector& f) override;
  void on_weights_changed() override;

 private:
  BvlsConfig config_;
  double eps_ = 0;
  Effectiveness wb_;  // W B
  BoxQpSolver::Matrix h_;
  BoxQpSolver qp_;
};

}  // namespace scorpion::vehicle::allocation
