// The navigation estimator alone, fed hand-made sensor samples (no simulator).
#include "vehicle/nav/NavEstimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vehicle/core/Euler.hpp"

using namespace scorpion::vehicle;

namespace {

constexpr std::int64_t kCycle = 5'000'000;  // 200 Hz
constexpr std::int64_t kMs = 1'000'000;

// A vehicle moving at a constant NED velocity with a fixed heading, seen by perfect sensors
// with the DVL at 8 Hz, 100 ms late, and optionally a USBL at 2 Hz, 500 ms late.
struct World {
  double yaw = 0;
  Eigen::Vector2d v_ned{0, 0};
  Eigen::Vector2d p0{0, 0};
  bool dvl = true;
  bool usbl = false;
  Eigen::Vector2d usbl_offset{0, 0};
  std::int64_t last_dvl = -1, last_usbl = -1;

  [[nodiscard]] Eigen::Vector2d position(std::int64_t t) const {
    return p0 + v_ned * static_cast<double>(t) * 1e-9;
  }
  core::VehicleState at(std::int64_t t, core::VehicleState prev) {
    core::VehicleState s = prev;
    s.t_mono_ns = t;
    s.attitude_wxyz = core::quaternion_from_euler_zyx(0, 0, yaw);
    s.depth_m = 2.0;
    const double c = std::cos(yaw), sn = std::sin(yaw);
    // Measurements taken on the 125 ms grid, delivered 100 ms later.
    const std::int64_t tm = ((t - 100 * kMs) / (125 * kMs)) * 125 * kMs;
    if (dvl && t >= 100 * kMs && tm != last_dvl) {
      last_dvl = tm;
      s.dvl_valid = true;
      s.dvl_t_mono_ns = tm;
      s.dvl_velocity_body = {c * v_ned.x() + sn * v_ned.y(), -sn * v_ned.x() + c * v_ned.y(), 0};
    }
    if (!dvl) s.dvl_valid = false;
    const std::int64_t tu = ((t - 500 * kMs) / (500 * kMs)) * 500 * kMs;
    if (usbl && t >= 500 * kMs && tu != last_usbl) {
      last_usbl = tu;
      s.usbl_valid = true;
      s.usbl_t_mono_ns = tu;
      const Eigen::Vector2d p = position(tu) + usbl_offset;
      s.usbl_position_ned = {p.x(), p.y(), 2.0};
    }
    return s;
  }
};

}  // namespace

TEST(NavEstimator, InvalidWithoutAPositionSource) {
  nav::NavEstimator est;
  World w;
  w.dvl = false;
  core::VehicleState s;
  for (std::int64_t t = kCycle; t < 2'000 * kMs; t += kCycle) s = w.at(t, s);
  const auto& e = est.update(s);
  EXPECT_FALSE(e.position_valid);
  EXPECT_FALSE(e.velocity_valid);
}

TEST(NavEstimator, DeadReckonsThroughTheDvlLatencyWithTheAttitudeOfTheMeasurement) {
  nav::NavEstimator est;
  World w;
  w.yaw = 0.7;  // the DVL reports in the body frame: rotation matters
  w.v_ned = {0.2, -0.1};
  core::VehicleState s;
  for (std::int64_t t = kCycle; t <= 20'000 * kMs; t += kCycle) {
    s = w.at(t, s);
    est.update(s);
  }
  const auto& e = est.estimate();
  ASSERT_TRUE(e.position_valid);
  // The first DVL measurement (t = 0) anchors the start point; constant velocity integrates
  // exactly, and the newest 100 ms are extrapolated.
  const Eigen::Vector2d truth = w.position(20'000 * kMs);
  EXPECT_NEAR(e.position_ned[0], truth.x(), 1e-9);
  EXPECT_NEAR(e.position_ned[1], truth.y(), 1e-9);
  EXPECT_NEAR(e.velocity_ned[0], 0.2, 1e-12);
  EXPECT_NEAR(e.velocity_ned[1], -0.1, 1e-12);
  EXPECT_GT(e.horizontal_sigma_m, 0.0);
}

TEST(NavEstimator, UncertaintyGrowsWithoutFixesAndLosingTheDvlInvalidates) {
  nav::NavEstimator est;
  World w;
  w.v_ned = {0.1, 0};
  core::VehicleState s;
  double sigma_10 = 0;
  for (std::int64_t t = kCycle; t <= 60'000 * kMs; t += kCycle) {
    s = w.at(t, s);
    est.update(s);
    if (t == 10'000 * kMs) sigma_10 = est.estimate().horizontal_sigma_m;
  }
  EXPECT_GT(est.estimate().horizontal_sigma_m, sigma_10 * 2);  // grows like sqrt(t) or faster
  w.dvl = false;
  for (std::int64_t t = 60'005 * kMs; t <= 61'200 * kMs; t += kCycle) {
    s = w.at(t, s);
    est.update(s);
  }
  EXPECT_FALSE(est.estimate().position_valid);
}

TEST(NavEstimator, DelayedUsblFixesPullADriftedEstimateBackAtTheFixTime) {
  nav::NavEstimator est;
  World w;
  w.usbl = true;
  w.v_ned = {0.3, 0.1};  // moving: a fix compared with the estimate *now* would be 0.16 m off
  // The DVL under-reads by 2 %: dead reckoning alone drifts.
  core::VehicleState s;
  for (std::int64_t t = kCycle; t <= 120'000 * kMs; t += kCycle) {
    s = w.at(t, s);
    s.dvl_velocity_body = {s.dvl_velocity_body[0] * 0.98, s.dvl_velocity_body[1] * 0.98, 0};
    est.update(s);
  }
  const auto& e = est.estimate();
  const Eigen::Vector2d truth = w.position(120'000 * kMs);
  // Dead reckoning alone would be 2 % of 38 m = 0.76 m off; the fixes hold it within a few cm
  // (a steady scale error leaves a small lag of the random-walk filter).
  EXPECT_LT((Eigen::Vector2d(e.position_ned[0], e.position_ned[1]) - truth).norm(), 0.1);
  EXPECT_GT(e.usbl_accepted, 200u);
  EXPECT_EQ(e.usbl_rejected, 0u);
  EXPECT_LT(e.horizontal_sigma_m, 0.05);
}

TEST(NavEstimator, AnOutlierIsRejectedByTheGateAndAPersistentJumpIsReacquired) {
  nav::NavEstimator est;
  World w;
  w.usbl = true;
  core::VehicleState s;
  std::int64_t t = kCycle;
  for (; t <= 30'000 * kMs; t += kCycle) {
    s = w.at(t, s);
    est.update(s);
  }
  // One fix 3 m off: rejected, estimate unmoved.
  w.usbl_offset = {3, 0};
  const auto before = est.estimate();
  for (; t <= 30'600 * kMs; t += kCycle) {
    s = w.at(t, s);
    est.update(s);
  }
  EXPECT_EQ(est.estimate().usbl_rejected, before.usbl_rejected + 1);
  EXPECT_NEAR(est.estimate().position_ned[0], before.position_ned[0], 1e-6);
  // The fixes keep saying 3 m: after a few rejections the estimate follows them.
  for (; t <= 60'000 * kMs; t += kCycle) {
    s = w.at(t, s);
    est.update(s);
  }
  EXPECT_NEAR(est.estimate().position_ned[0], 3.0, 0.1);
}

TEST(NavEstimator, DepthRateComesFromTheDepthSensor) {
  nav::NavEstimator est;
  core::VehicleState s;
  for (std::int64_t t = kCycle; t <= 10'000 * kMs; t += kCycle) {
    s.t_mono_ns = t;
    // 25 Hz samples of a vehicle sinking at 0.2 m/s.
    s.depth_m = 1.0 + 0.2 * static_cast<double>((t / (40 * kMs)) * 40 * kMs) * 1e-9;
    est.update(s);
  }
  EXPECT_NEAR(est.estimate().depth_rate_m_s, 0.2, 0.01);
}

TEST(NavEstimator, ConfigValidationNamesTheField) {
  nav::NavConfig c;
  c.usbl_sigma_m = -1;
  try {
    nav::NavEstimator e(c);
    FAIL();
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("usbl_sigma_m"), std::string::npos);
  }
}

namespace {

// The down camera's odometry at 10 Hz, 50 ms late: positions in its own frame (origin where it
// started), plus a bounded error pattern (the odometry's, against a keyframe: it does not grow).
core::VehicleState visual_at(std::int64_t t, const Eigen::Vector2d& v_ned, bool trusted,
                             core::VehicleState prev) {
  core::VehicleState s = prev;
  s.t_mono_ns = t;
  s.attitude_wxyz = core::quaternion_from_euler_zyx(0, 0, 0.3);
  s.depth_m = 3.0;
  const std::int64_t tm = ((t - 50 * kMs) / (100 * kMs)) * 100 * kMs;
  if (t >= 50 * kMs && tm != s.visual_t_mono_ns) {
    const double ts = static_cast<double>(tm) * 1e-9;
    const Eigen::Vector2d p =
        v_ned * ts + 0.004 * Eigen::Vector2d(std::sin(7 * ts), std::cos(5 * ts));
    s.visual_valid = trusted;
    s.visual_low_texture = !trusted;
    s.visual_t_mono_ns = tm;
    if (trusted) s.visual_position_ne = {p.x(), p.y()};
  }
  return s;
}

}  // namespace

TEST(NavEstimator, TheDownCamerasPositionsDeadReckonWithoutADvl) {
  nav::NavEstimator nav;
  core::VehicleState s;
  const Eigen::Vector2d v(0.2, -0.1);
  for (std::int64_t t = 0; t <= 30'000 * kMs; t += kCycle) {
    s = visual_at(t, v, true, s);
    nav.update(s);
  }
  const auto& e = nav.estimate();
  ASSERT_TRUE(e.position_valid);
  ASSERT_TRUE(e.velocity_valid);
  // 30 s at (0.2, -0.1) m/s: within the odometry's own few millimetres plus the 50 ms latency's
  // extrapolation, not a growing error.
  EXPECT_NEAR(e.position_ned[0], 6.0, 0.02);
  EXPECT_NEAR(e.position_ned[1], -3.0, 0.02);
  EXPECT_NEAR(e.velocity_ned[0], 0.2, 0.03);
  EXPECT_NEAR(e.velocity_ned[1], -0.1, 0.03);
  EXPECT_LT(e.horizontal_sigma_m, 0.2);

  // Too little texture: untrusted frames; the source outlives a few of them, not 0.5 s.
  const std::int64_t t0 = 30'000 * kMs;
  bool valid_at_0_3 = false;
  for (std::int64_t t = t0 + kCycle; t <= t0 + 1'000 * kMs; t += kCycle) {
    s = visual_at(t, v, false, s);
    nav.update(s);
    if (t == t0 + 300 * kMs) valid_at_0_3 = nav.estimate().position_valid;
  }
  EXPECT_TRUE(valid_at_0_3);
  EXPECT_FALSE(nav.estimate().position_valid);
}
