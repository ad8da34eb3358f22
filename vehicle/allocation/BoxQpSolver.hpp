#pragma once

#include <array>
#include <cstdint>

#include "vehicle/allocation/EffectivenessMatrix.hpp"

namespace scorpion::vehicle::allocation {

// min 1/2 x'Hx + g'x subject to lo <= x <= hi, H symmetric positive definite, n <= 12:
// a primal active-set method on the bounds (each step solves the free variables exactly by
// Cholesky, then either stops at the first bound it meets or frees the bound whose
// multiplier has the wrong sign). Every iterate is feasible and none raises the objective,
// so the answer at the iteration cap is the best feasible iterate. Warm-starts from the
// working set of the previous call. No heap allocation.
class BoxQpSolver {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                               core::kMaxThrusters, core::kMaxThrusters>;
  using Vector = ThrustVector;
  enum class Bound : std::uint8_t { kFree, kLower, kUpper };

  struct Report {
    int iterations = 0;      // subproblems solved
    bool converged = false;  // KKT conditions hold (false: stopped by the cap)
  };

  explicit BoxQpSolver(int max_iterations = 50);

  // x receives the answer. lo <= hi is assumed (the caller validates).
  Report solve(const Matrix& h, const Vector& g, const Vector& lo, const Vector& hi, Vector& x);
  // The next solve starts cold (every variable free, from the point of the box nearest 0).
  void reset() { size_ = 0; }

  void set_max_iterations(int n) { max_iterations_ = n < 1 ? 1 : n; }
  [[nodiscard]] int max_iterations() const { return max_iterations_; }
  // The working set after the last solve (entries beyond its size are meaningless).
  [[nodiscard]] const std::array<Bound, core::kMaxThrusters>& working_set() const { return set_; }

 private:
  int max_iterations_;
  int size_ = 0;  // size of the remembered working set; 0 = none
  std::array<Bound, core::kMaxThrusters> set_{};
  Vector last_x_;
};

}  // namespace scorpion::vehicle::allocation
