#include "vehicle/photosphere/BundleAdjuster.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace scorpion::vehicle::photosphere {

Eigen::Matrix3d BundleAdjuster::exp(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

Eigen::Vector3d BundleAdjuster::log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

namespace {

Eigen::Vector3d ray(const Eigen::Vector2d& x, double focal) {
  return Eigen::Vector3d(x.x() / focal, x.y() / focal, 1.0).normalized();
}

// A match's residual in pixels: the difference of its two rays in the world, times the focal.
Eigen::Vector3d match_residual(const Eigen::Matrix3d& ri, const Eigen::Matrix3d& rj, double focal,
                               const BundleMatch& m) {
  return (ri * ray(m.xi, focal) - rj * ray(m.xj, focal)) * focal;
}

double huber_weight(double r, double k) {
  return r <= k ? 1.0 : k / r;
}

}  // namespace

BundleAdjuster::Result BundleAdjuster::adjust(
    std::vector<Eigen::Matrix3d>& rotations, double& focal,
    const std::vector<std::optional<Eigen::Matrix3d>>& priors,
    const std::vector<BundleMatch>& matches) const {
  Result result;
  const int n = static_cast<int>(rotations.size());
  if (n == 0) return result;
  const bool any_prior =
      std::any_of(priors.begin(), priors.end(), [](const auto& p) { return p.has_value(); });
  // Priors in use: the given ones, or the first frame held where it is.
  std::vector<std::optional<Eigen::Matrix3d>> held(static_cast<std::size_t>(n));
  std::vector<double> prior_sigma(static_cast<std::size_t>(n), options_.prior_sigma_rad);
  if (any_prior) {
    for (int k = 0; k < n && k < static_cast<int>(priors.size()); ++k) {
      held[static_cast<std::size_t>(k)] = priors[static_cast<std::size_t>(k)];
    }
  } else {
    held[0] = rotations[0];
    prior_sigma[0] = 1e-4;
  }
  const int focal_index = 3 * n;
  const int dim = 3 * n + (options_.refine_focal ? 1 : 0);

  auto cost_of = [&](const std::vector<Eigen::Matrix3d>& rs, double f, double* rms_px) {
    double cost = 0, sq = 0;
    for (const auto& m : matches) {
      const double r =
          match_residual(rs[static_cast<std::size_t>(m.i)], rs[static_cast<std::size_t>(m.j)], f, m)
              .norm();
      sq += r * r;
      const double k = options_.huber_px;
      cost += r <= k ? r * r : 2 * k * r - k * k;
    }
    for (int k = 0; k < n; ++k) {
      const auto& p = held[static_cast<std::size_t>(k)];
      if (!p) continue;
      const double e = log(p->transpose() * rs[static_cast<std::size_t>(k)]).norm() /
                       prior_sigma[static_cast<std::size_t>(k)];
      cost += e * e;
    }
    if (rms_px) {
      *rms_px = matches.empty() ? 0 : std::sqrt(sq / static_cast<double>(matches.size()));
    }
    return cost;
  };

  double cost = cost_of(rotations, focal, &result.initial_rms_px);
  double lambda = 1e-3;
  constexpr double kStep = 1e-6;
  for (int it = 0; it < options_.max_iterations; ++it) {
    result.iterations = it + 1;
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(dim, dim);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(dim);
    for (const auto& m : matches) {
      const auto& ri = rotations[static_cast<std::size_t>(m.i)];
      const auto& rj = rotations[static_cast<std::size_t>(m.j)];
      const Eigen::Vector3d r0 = match_residual(ri, rj, focal, m);
      const double w = huber_weight(r0.norm(), options_.huber_px);
      Eigen::Matrix<double, 3, 7> jac;
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a] = kStep;
        jac.col(a) = (match_residual(ri * exp(d), rj, focal, m) -
                      match_residual(ri * exp(-d), rj, focal, m)) /
                     (2 * kStep);
        jac.col(3 + a) = (match_residual(ri, rj * exp(d), focal, m) -
                          match_residual(ri, rj * exp(-d), focal, m)) /
                         (2 * kStep);
      }
      const double df = focal * kStep;
      jac.col(6) = (match_residual(ri, rj, focal + df, m) - match_residual(ri, rj, focal - df, m)) /
                   (2 * kStep);  // per unit of log focal
      const int idx[7] = {3 * m.i,     3 * m.i + 1, 3 * m.i + 2, 3 * m.j,
                          3 * m.j + 1, 3 * m.j + 2, focal_index};
      const int used = options_.refine_focal ? 7 : 6;
      for (int a = 0; a < used; ++a) {
        g[idx[a]] += w * jac.col(a).dot(r0);
        for (int b = 0; b < used; ++b) h(idx[a], idx[b]) += w * jac.col(a).dot(jac.col(b));
      }
    }
    for (int k = 0; k < n; ++k) {
      const auto& p = held[static_cast<std::size_t>(k)];
      if (!p) continue;
      // e = log(P^T R exp(d)) / sigma ~ (log(P^T R) + d) / sigma for small errors.
      const double s = prior_sigma[static_cast<std::size_t>(k)];
      const Eigen::Vector3d e = log(p->transpose() * rotations[static_cast<std::size_t>(k)]) / s;
      for (int a = 0; a < 3; ++a) {
        g[3 * k + a] += e[a] / s;
        h(3 * k + a, 3 * k + a) += 1 / (s * s);
      }
    }
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::MatrixXd damped = h;
      for (int d = 0; d < dim; ++d) damped(d, d) += lambda * std::max(h(d, d), 1e-9);
      const Eigen::VectorXd step = -damped.ldlt().solve(g);
      std::vector<Eigen::Matrix3d> trial = rotations;
      for (int k = 0; k < n; ++k) {
        trial[static_cast<std::size_t>(k)] =
            rotations[static_cast<std::size_t>(k)] * exp(step.segment<3>(3 * k));
      }
      const double trial_focal =
          options_.refine_focal ? focal * std::exp(step[focal_index]) : focal;
      const double trial_cost = cost_of(trial, trial_focal, nullptr);
      if (trial_cost < cost) {
        const bool small = step.norm() < 1e-9 || cost - trial_cost < 1e-10 * cost;
        rotations = std::move(trial);
        focal = trial_focal;
        cost = trial_cost;
        lambda = std::max(lambda / 3, 1e-9);
        improved = true;
        if (small) it = options_.max_iterations;
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
  }
  cost_of(rotations, focal, &result.final_rms_px);
  result.residual_px.reserve(matches.size());
  for (const auto& m : matches) {
    result.residual_px.push_back(match_residual(rotations[static_cast<std::size_t>(m.i)],
                                                rotations[static_cast<std::size_t>(m.j)], focal, m)
                                     .norm());
  }
  return result;
}

}  // namespace scorpion::vehicle::photosphere
