#pragma once

#include "vehicle/allocation/AllocationLimits.hpp"
#include "vehicle/allocation/AllocationResult.hpp"
#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/allocation/PwmMapper.hpp"

namespace scorpion::vehicle::allocation {

// tau_desired -> thrusts -> PWM, and the wrench they really make. Subclasses provide the
// thrusts (solve); the rest is shared, so every allocator is judged on the same ESC model.
// allocate() does not touch the heap. Not thread-safe: one instance per thread.
class Allocator {
 public:
  // b: the effectiveness matrix; mapper: the ESC model for the same thrusters; nominal: the
  // limits that set the default weights W = diag(1 / axis capacity). Throws
  // std::invalid_argument naming what does not fit.
  Allocator(const Effectiveness& b, PwmMapper mapper, const AllocationLimits& nominal);
  virtual ~Allocator() = default;
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;

  // One control cycle. The current budget, when exceeded, scales the solution down
  // uniformly to just within it (the achieved wrench keeps its direction; the budget
  // overrides the slew window's lower side). Then each thruster goes through PwmMapper.
  AllocationResult allocate(const Wrench& tau_desired, const AllocationLimits& limits);

  // Forget the warm start and every thruster's running state.
  virtual void reset() { mapper_.reset(); }

  // Diagonal weights on the wrench error (per axis, each finite and > 0).
  void set_weights(const Wrench& w);
  [[nodiscard]] const Wrench& weights() const { return w_; }
  [[nodiscard]] const Effectiveness& effectiveness() const { return b_; }
  [[nodiscard]] const PwmMapper& mapper() const { return mapper_; }
  [[nodiscard]] int size() const { return static_cast<int>(b_.cols()); }

 protected:
  struct SolveReport {
    int iterations = 0;
    AllocationStatus status = AllocationStatus::kOptimal;
  };
  // The thrusts within limits for tau_desired; called with validated input only.
  virtual SolveReport solve(const Wrench& tau_desired, const AllocationLimits& limits,
                            ThrustVector& f) = 0;
  // After set_weights: refresh whatever depends on W.
  virtual void on_weights_changed() {}

 private:
  [[nodiscard]] double running_current(const ThrustVector& f) const;
  // The largest scale s in [0, 1] found with current(s f) <= budget_a (over_at_one: the
  // excess at s = 1).
  [[nodiscard]] double budget_scale(const ThrustVector& f, double budget_a,
                                    double over_at_one) const;

  Effectiveness b_;
  Wrench w_;
  PwmMapper mapper_;
};

}  // namespace scorpion::vehicle::allocation
