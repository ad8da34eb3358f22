#include "vehicle/photosphere/RotationRansac.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

namespace scorpion::vehicle::photosphere {

Eigen::Matrix3d RotationRansac::kabsch(const std::vector<RayPair>& pairs,
                                       const std::vector<int>& use) {
  if (use.size() < 2) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (const int i : use) {
    const auto& p = pairs[static_cast<std::size_t>(i)];
    h += p.a * p.b.transpose();
  }
  if (use.size() == 2) {
    // Two rays leave the axis along their cross products free in the sum; add it as a third.
    const auto& p = pairs[static_cast<std::size_t>(use[0])];
    const auto& q = pairs[static_cast<std::size_t>(use[1])];
    const Eigen::Vector3d ca = p.a.cross(q.a), cb = p.b.cross(q.b);
    if (ca.norm() > 1e-9 && cb.norm() > 1e-9) h += ca.normalized() * cb.normalized().transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

namespace {

std::vector<int> inliers_of(const std::vector<RayPair>& pairs, const Eigen::Matrix3d& r,
                            double cos_threshold) {
  std::vector<int> out;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i].a.dot(r * pairs[i].b) >= cos_threshold) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace

RotationRansac::Result RotationRansac::estimate(const std::vector<RayPair>& pairs) const {
  Result best;
  if (pairs.size() < 3) return best;
  const double cos_threshold = std::cos(threshold_);
  std::mt19937 rng(seed_);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(pairs.size()) - 1);
  int needed = max_iterations_;
  for (int it = 0; it < needed && it < max_iterations_; ++it) {
    const int i = pick(rng);
    int j = pick(rng);
    if (j == i) j = (i + 1) % static_cast<int>(pairs.size());
    // Two rays too close together fix no rotation.
    if (pairs[static_cast<std::size_t>(i)].a.cross(pairs[static_cast<std::size_t>(j)].a).norm() <
        1e-3) {
      continue;
    }
    const Eigen::Matrix3d r = kabsch(pairs, {i, j});
    auto in = inliers_of(pairs, r, cos_threshold);
    if (in.size() > best.inliers.size()) {
      best.r = r;
      best.inliers = std::move(in);
      // Adaptive stop: enough samples that an all-inlier one was drawn with 99.9 % odds.
      const double w = static_cast<double>(best.inliers.size()) / static_cast<double>(pairs.size());
      const double p_good = w * w;
      if (p_good >= 1.0) {
        needed = it + 1;
      } else if (p_good > 0) {
        needed = std::min(max_iterations_,
                          static_cast<int>(std::ceil(std::log(1e-3) / std::log(1.0 - p_good))));
      }
    }
  }
  if (best.inliers.size() < 3) return Result{};
  // Refit on the inliers, then take the inliers of the refit (twice is enough to settle).
  for (int pass = 0; pass < 2; ++pass) {
    best.r = kabsch(pairs, best.inliers);
    best.inliers = inliers_of(pairs, best.r, cos_threshold);
    if (best.inliers.size() < 3) return Result{};
  }
  double sum = 0;
  for (const int i : best.inliers) {
    const auto& p = pairs[static_cast<std::size_t>(i)];
    const Eigen::Vector3d rb = best.r * p.b;
    const double angle = std::atan2(p.a.cross(rb).norm(), p.a.dot(rb));
    sum += angle * angle;
  }
  best.rms_rad = std::sqrt(sum / static_cast<double>(best.inliers.size()));
  best.ok = true;
  return best;
}

}  // namespace scorpion::vehicle::photosphere
