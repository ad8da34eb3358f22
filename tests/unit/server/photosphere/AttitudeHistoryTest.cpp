// AttitudeHistory: a frame's attitude at its own capture time, between the samples around it.
#include "server/photosphere/AttitudeHistory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

using scorpion::server::photosphere::AttitudeHistory;

namespace {
AttitudeHistory::Sample yawed(std::int64_t t_ms, double yaw_deg) {
  const Eigen::Quaterniond q(
      Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()));
  AttitudeHistory::Sample s;
  s.t_mono_ns = t_ms * 1'000'000;
  s.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
  s.position_ned = {static_cast<double>(t_ms) / 1000, 0, 2};
  return s;
}
double yaw_deg(const AttitudeHistory::Sample& s) {
  const auto& q = s.attitude_wxyz;
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3])) * 180 /
         std::numbers::pi;
}
}  // namespace

TEST(AttitudeHistory, InterpolatesBetweenTheSamplesAroundTheTime) {
  AttitudeHistory h;
  h.add(yawed(0, 10));
  h.add(yawed(10, 12));
  h.add(yawed(20, 14));
  const auto mid = h.at(15'000'000);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(yaw_deg(*mid), 13.0, 1e-9);
  EXPECT_NEAR(mid->position_ned[0], 0.015, 1e-12);
  EXPECT_NEAR(yaw_deg(*h.at(10'000'000)), 12.0, 1e-9);
}

TEST(AttitudeHistory, InterpolatesAcrossNorth) {
  AttitudeHistory h;
  h.add(yawed(0, 179));
  h.add(yawed(10, -179));  // 2 deg of turn through 180, not 358 back
  EXPECT_NEAR(std::abs(yaw_deg(*h.at(5'000'000))), 180.0, 1e-9);
}

TEST(AttitudeHistory, NeverGuessesOutsideWhatItHolds) {
  AttitudeHistory h;
  EXPECT_FALSE(h.at(0));
  h.add(yawed(100, 0));
  h.add(yawed(110, 1));
  EXPECT_FALSE(h.at(99'000'000));
  EXPECT_FALSE(h.at(111'000'000));
  h.add(yawed(105, 5));  // older than the newest: ignored
  EXPECT_NEAR(yaw_deg(*h.at(105'000'000)), 0.5, 1e-9);
}

TEST(AttitudeHistory, KeepsOnlyTheRecentPast) {
  AttitudeHistory h(1'000'000'000);
  for (int t = 0; t <= 3000; t += 10) h.add(yawed(t, t / 100.0));
  EXPECT_FALSE(h.at(1'500'000'000));
  EXPECT_TRUE(h.at(2'500'000'000));
}
