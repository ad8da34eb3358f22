#include "vehicle/photosphere/RotationRansac.hpp"

#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace scorpion::vehicle::photosphere {
namespace {

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Rays of a camera's field of view (about 60 deg across), as a yaw sweep's neighbours see them.
std::vector<RayPair> scene(const Eigen::Matrix3d& r, int inliers, int outliers, double noise_rad,
                           std::mt19937& rng) {
  std::uniform_real_distribution<double> across(-0.55, 0.55);
  std::normal_distribution<double> noise(0, noise_rad);
  std::vector<RayPair> out;
  for (int k = 0; k < inliers; ++k) {
    const Eigen::Vector3d b = Eigen::Vector3d(across(rng), across(rng) * 0.6, 1).normalized();
    Eigen::Vector3d a = r * b;
    a = (a + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))).normalized();
    out.push_back({a, b});
  }
  for (int k = 0; k < outliers; ++k) {
    out.push_back({Eigen::Vector3d(across(rng), across(rng), 1).normalized(),
                   Eigen::Vector3d(across(rng), across(rng), 1).normalized()});
  }
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

TEST(RotationRansac, FindsTheTurnAmongFortyPercentOutliers) {
  std::mt19937 rng(3);
  const Eigen::Matrix3d truth = (Eigen::AngleAxisd(0.17, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  const auto pairs = scene(truth, 150, 100, 0.0005, rng);
  const RotationRansac ransac(0.003);
  const auto r = ransac.estimate(pairs);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(angle_between(r.r, truth), 2e-4);
  // Nearly every true pair and hardly any random one (a random pair may fall within 3 mrad).
  EXPECT_GE(r.inliers.size(), 145U);
  EXPECT_LE(r.inliers.size(), 155U);
  EXPECT_LT(r.rms_rad, 0.0015);
}

TEST(RotationRansac, RefusesPureNoise) {
  std::mt19937 rng(4);
  const auto pairs = scene(Eigen::Matrix3d::Identity(), 0, 200, 0, rng);
  const auto r = RotationRansac(0.002).estimate(pairs);
  // Whatever it finds explains only a handful of random pairs.
  if (r.ok) {
    EXPECT_LT(r.inliers.size(), 12U);
  }
  EXPECT_FALSE(RotationRansac(0.002).estimate({}).ok);
}

TEST(RotationRansac, KabschIsExactOnCleanRays) {
  std::mt19937 rng(5);
  const Eigen::Matrix3d truth =
      Eigen::AngleAxisd(-0.4, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  const auto pairs = scene(truth, 10, 0, 0, rng);
  std::vector<int> all(pairs.size());
  std::iota(all.begin(), all.end(), 0);
  EXPECT_LT(angle_between(RotationRansac::kabsch(pairs, all), truth), 1e-9);
  EXPECT_LT(angle_between(RotationRansac::kabsch(pairs, {0, 1}), truth), 1e-9);
}

}  // namespace
}  // namespace scorpion::vehicle::photosphere
