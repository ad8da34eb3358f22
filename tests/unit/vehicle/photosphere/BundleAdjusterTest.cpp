#include "vehicle/photosphere/BundleAdjuster.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace scorpion::vehicle::photosphere {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kFocal = 500;

// A ring of cameras looking 30 deg down, turning about the vertical, and the matches that
// points round them make between every pair that sees them (pixels with half a pixel of noise).
struct Ring {
  std::vector<Eigen::Matrix3d> truth;
  std::vector<BundleMatch> matches;

  explicit Ring(int n, std::mt19937& rng) {
    Eigen::Matrix3d level;
    level.col(0) = Eigen::Vector3d::UnitY();
    level.col(1) = Eigen::Vector3d::UnitZ();
    level.col(2) = Eigen::Vector3d::UnitX();
    for (int k = 0; k < n; ++k) {
      truth.push_back(Eigen::AngleAxisd(2 * std::numbers::pi * k / n, Eigen::Vector3d::UnitZ()) *
                      level * Eigen::AngleAxisd(-30 * kDeg, Eigen::Vector3d::UnitX()));
    }
    std::uniform_real_distribution<double> heading(-std::numbers::pi, std::numbers::pi);
    std::uniform_real_distribution<double> elevation(-50 * kDeg, -10 * kDeg);
    std::normal_distribution<double> noise(0, 0.5);
    for (int p = 0; p < 40 * n; ++p) {
      const double h = heading(rng), e = elevation(rng);
      const Eigen::Vector3d d(std::cos(e) * std::cos(h), std::cos(e) * std::sin(h), -std::sin(e));
      std::vector<std::pair<int, Eigen::Vector2d>> seen;
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d c = truth[static_cast<std::size_t>(k)].transpose() * d;
        if (c.z() <= 0) continue;
        const Eigen::Vector2d x(kFocal * c.x() / c.z() + noise(rng),
                                kFocal * c.y() / c.z() + noise(rng));
        if (std::abs(x.x()) < 320 && std::abs(x.y()) < 180) seen.emplace_back(k, x);
      }
      for (std::size_t a = 0; a + 1 < seen.size(); ++a) {
        matches.push_back({seen[a].first, seen[a + 1].first, seen[a].second, seen[a + 1].second});
      }
    }
  }
};

double error_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg;
}

TEST(BundleAdjuster, PullsCompassErrorsOutOfASweep) {
  std::mt19937 rng(11);
  const Ring ring(24, rng);
  std::normal_distribution<double> yaw(0, 3 * kDeg);
  std::vector<std::optional<Eigen::Matrix3d>> priors;
  std::vector<Eigen::Matrix3d> start;
  for (const auto& t : ring.truth) {
    const Eigen::Matrix3d p = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()) * t;
    priors.emplace_back(p);
    start.push_back(p);
  }
  double focal = kFocal;
  const auto r = BundleAdjuster().adjust(start, focal, priors, ring.matches);
  EXPECT_GT(r.initial_rms_px, 10);
  EXPECT_LT(r.final_rms_px, 1.0);
  // The sweep's shape is exact; its heading as a whole is the priors' mean, within
  // 3 deg / sqrt(24) of the truth.
  const Eigen::Matrix3d offset = ring.truth[0] * start[0].transpose();
  for (std::size_t k = 0; k < start.size(); ++k) {
    EXPECT_LT(error_deg(offset * start[k], ring.truth[k]), 0.05) << "frame " << k;
    EXPECT_LT(error_deg(start[k], ring.truth[k]), 2.0) << "frame " << k;
  }
}

TEST(BundleAdjuster, FindsTheFocalLengthWithoutPriors) {
  std::mt19937 rng(12);
  const Ring ring(18, rng);
  std::vector<Eigen::Matrix3d> start;
  std::normal_distribution<double> wobble(0, 1.5 * kDeg);
  for (std::size_t k = 0; k < ring.truth.size(); ++k) {
    start.push_back(k == 0
                        ? ring.truth[0]
                        : Eigen::Matrix3d(Eigen::AngleAxisd(wobble(rng), Eigen::Vector3d::UnitZ()) *
                                          ring.truth[k]));
  }
  double focal = 450;  // 10 % short
  BundleAdjuster::Options o;
  o.refine_focal = true;
  const auto r = BundleAdjuster(o).adjust(start, focal, {}, ring.matches);
  EXPECT_NEAR(focal, kFocal, 2.0);
  EXPECT_LT(r.final_rms_px, 1.0);
  for (std::size_t k = 0; k < start.size(); ++k) {
    // Relative to the held first frame: the noise adds up along the ring (0.1 deg: 0.9 px).
    EXPECT_LT(error_deg(start[k], ring.truth[k]), 0.1) << "frame " << k;
  }
}

TEST(BundleAdjuster, ExpAndLogAreInverse) {
  const Eigen::Vector3d w(0.1, -0.4, 0.25);
  EXPECT_LT((BundleAdjuster::log(BundleAdjuster::exp(w)) - w).norm(), 1e-12);
  EXPECT_TRUE(BundleAdjuster::exp(Eigen::Vector3d::Zero()).isIdentity());
}

}  // namespace
}  // namespace scorpion::vehicle::photosphere
