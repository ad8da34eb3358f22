#include "vehicle/allocation/BoxQpSolver.hpp"

#include <algorithm>
#include <cmath>

namespace scorpion::vehicle::allocation {

namespace {

using Matrix = BoxQpSolver::Matrix;
using Vector = BoxQpSolver::Vector;
using Bound = BoxQpSolver::Bound;

// Solves A z = b in place of b for the leading m x m block of a (SPD); false if not SPD.
bool cholesky_solve(Matrix& a, int m, Vector& b) {
  for (int j = 0; j < m; ++j) {
    double d = a(j, j);
    for (int k = 0; k < j; ++k) {
      d -= a(j, k) * a(j, k);
    }
    if (!(d > 0.0)) {
      return false;
    }
    const double l = std::sqrt(d);
    a(j, j) = l;
    for (int i = j + 1; i < m; ++i) {
      double s = a(i, j);
      for (int k = 0; k < j; ++k) {
        s -= a(i, k) * a(j, k);
      }
      a(i, j) = s / l;
    }
  }
  for (int i = 0; i < m; ++i) {
    double s = b(i);
    for (int k = 0; k < i; ++k) {
      s -= a(i, k) * b(k);
    }
    b(i) = s / a(i, i);
  }
  for (int i = m - 1; i >= 0; --i) {
    double s = b(i);
    for (int k = i + 1; k < m; ++k) {
      s -= a(k, i) * b(k);
    }
    b(i) = s / a(i, i);
  }
  return true;
}

}  // namespace

BoxQpSolver::BoxQpSolver(int max_iterations)
    : max_iterations_(max_iterations < 1 ? 1 : max_iterations) {}

BoxQpSolver::Report BoxQpSolver::solve(const Matrix& h, const Vector& g, const Vector& lo,
                                       const Vector& hi, Vector& x) {
  const int n = static_cast<int>(g.size());
  x.resize(n);
  const bool warm = size_ == n;
  for (int i = 0; i < n; ++i) {
    auto& b = set_[static_cast<std::size_t>(i)];
    if (!warm) {
      b = Bound::kFree;
    }
    if (lo(i) == hi(i)) {
      b = Bound::kLower;  // a fixed variable never moves
    }
    const double start = warm ? last_x_(i) : 0.0;
    x(i) = b == Bound::kLower   ? lo(i)
           : b == Bound::kUpper ? hi(i)
                                : std::clamp(start, lo(i), hi(i));
  }

  // Scale for the tolerances: the size of the gradient's terms.
  double scale = g.cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i) {
    const double reach = std::max({1.0, std::abs(lo(i)), std::abs(hi(i))});
    scale = std::max(scale, h.row(i).cwiseAbs().maxCoeff() * reach);
  }
  const double grad_tol = 1e-13 * scale;

  Report report;
  std::array<int, core::kMaxThrusters> free_index{};
  Matrix hff(n, n);
  Vector z(n);
  Vector grad(n);
  if (warm) {
    // Keep only the remembered bounds that the gradient still presses against: freeing the
    // others now saves one iteration each when the demand has moved far.
    grad.noalias() = h * x;
    grad += g;
    for (int i = 0; i < n; ++i) {
      auto& b = set_[static_cast<std::size_t>(i)];
      if ((b == Bound::kLower && grad(i) < 0.0 && lo(i) < hi(i)) ||
          (b == Bound::kUpper && grad(i) > 0.0 && lo(i) < hi(i))) {
        b = Bound::kFree;
      }
    }
  }
  while (report.iterations < max_iterations_) {
    ++report.iterations;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      if (set_[static_cast<std::size_t>(i)] == Bound::kFree) {
        free_index[static_cast<std::size_t>(m++)] = i;
      }
    }
    // The minimiser over the free variables with the others held at their bounds.
    for (int a = 0; a < m; ++a) {
      const int i = free_index[static_cast<std::size_t>(a)];
      double rhs = -g(i);
      for (int k = 0; k < n; ++k) {
        if (set_[static_cast<std::size_t>(k)] != Bound::kFree) {
          rhs -= h(i, k) * x(k);
        }
      }
      z(a) = rhs;
      for (int c = 0; c <= a; ++c) {
        hff(a, c) = h(i, free_index[static_cast<std::size_t>(c)]);
      }
    }
    if (!cholesky_solve(hff, m, z)) {
      break;  // H not positive definite: keep the feasible x
    }

    // Walk toward it; stop at the first bound in the way.
    double alpha = 1.0;
    int blocking = -1;
    Bound blocking_bound = Bound::kFree;
    for (int a = 0; a < m; ++a) {
      const int i = free_index[static_cast<std::size_t>(a)];
      const double tol = 1e-12 * (1.0 + std::abs(hi(i)) + std::abs(lo(i)));
      double step = 2.0;
      Bound bound = Bound::kFree;
      if (z(a) > hi(i) + tol) {
        step = (hi(i) - x(i)) / (z(a) - x(i));
        bound = Bound::kUpper;
      } else if (z(a) < lo(i) - tol) {
        step = (lo(i) - x(i)) / (z(a) - x(i));
        bound = Bound::kLower;
      }
      if (step < alpha) {
        alpha = std::max(step, 0.0);
        blocking = i;
        blocking_bound = bound;
      }
    }
    for (int a = 0; a < m; ++a) {
      const int i = free_index[static_cast<std::size_t>(a)];
      x(i) = std::clamp(x(i) + alpha * (z(a) - x(i)), lo(i), hi(i));
    }
    if (blocking >= 0) {
      set_[static_cast<std::size_t>(blocking)] = blocking_bound;
      x(blocking) = blocking_bound == Bound::kUpper ? hi(blocking) : lo(blocking);
      continue;
    }

    // At the face's minimiser: free the bound whose multiplier is most wrong, if any.
    grad.noalias() = h * x;
    grad += g;
    int worst = -1;
    double worst_violation = grad_tol;
    for (int i = 0; i < n; ++i) {
      const Bound b = set_[static_cast<std::size_t>(i)];
      if (b == Bound::kFree || lo(i) == hi(i)) {
        continue;
      }
      const double violation = b == Bound::kLower ? -grad(i) : grad(i);
      if (violation > worst_violation) {
        worst_violation = violation;
        worst = i;
      }
    }
    if (worst < 0) {
      report.converged = true;
      break;
    }
    set_[static_cast<std::size_t>(worst)] = Bound::kFree;
  }

  size_ = n;
  last_x_ = x;
  return report;
}

}  // namespace scorpion::vehicle::allocation
