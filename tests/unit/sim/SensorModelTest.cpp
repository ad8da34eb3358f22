#include "vehicle/sim/SensorModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "vehicle/core/Euler.hpp"

using namespace scorpion::vehicle;
using namespace scorpion::vehicle::sim;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Stats {
  double mean;
  double sigma;
};

Stats stats_of(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return {m, std::sqrt(s / static_cast<double>(x.size() - 1))};
}

BodyState truth_at(double depth) {
  BodyState s;
  s.position_ned = {1.0, -2.0, depth};
  const auto q = core::quaternion_from_euler_zyx(0.1, -0.05, 1.0);
  s.attitude = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  s.nu << 0.2, -0.1, 0.05, 0.01, -0.02, 0.03;
  return s;
}

constexpr int kN = 20000;

}  // namespace

TEST(SensorModel, DepthNoiseAndRate) {
  SensorModel m(SensorConfig{});
  const BodyState truth = truth_at(2.0);
  core::VehicleState out;
  std::vector<double> depth;
  for (int i = 0; i < kN; ++i) {
    const std::int64_t t = i * 40'000'000LL;  // exactly the 25 Hz period
    m.sample(t, truth, out);
    depth.push_back(out.depth_m - 2.0);
    // In between its samples the sensor holds its value.
    const double held = out.depth_m;
    m.sample(t + 20'000'000, truth, out);
    ASSERT_EQ(out.depth_m, held);
  }
  const auto s = stats_of(depth);
  EXPECT_NEAR(s.mean, 0, 4 * 0.002 / std::sqrt(kN));
  EXPECT_NEAR(s.sigma, 0.002, 0.002 * 0.05);
}

TEST(SensorModel, DepthSaturatesAtTheBar02Range) {
  SensorModel m(SensorConfig{});
  core::VehicleState out;
  m.sample(0, truth_at(15.0), out);
  EXPECT_LE(out.depth_m, 10.0);
  EXPECT_GT(out.depth_m, 9.9);
}

TEST(SensorModel, AttitudeAndGyroNoise) {
  SensorConfig c;
  SensorModel m(c);
  const BodyState truth = truth_at(2.0);
  core::VehicleState out;
  std::vector<double> roll, pitch, yaw, gyro;
  for (int i = 0; i < kN; ++i) {
    m.sample(i * 5'000'000LL, truth, out);  // 200 Hz
    const auto e = core::euler_zyx_from_quaternion(out.attitude_wxyz);
    roll.push_back(e[0] - 0.1);
    pitch.push_back(e[1] + 0.05);
    yaw.push_back(core::wrap_pi(e[2] - 1.0));
    // The bias moves slowly enough that rate - truth - bias is the white part.
    gyro.push_back(out.rates_body[2] - truth.nu[5] - m.gyro_bias()[2]);
  }
  EXPECT_NEAR(stats_of(roll).sigma, 0.2 * kDeg, 0.2 * kDeg * 0.05);
  EXPECT_NEAR(stats_of(pitch).sigma, 0.2 * kDeg, 0.2 * kDeg * 0.05);
  EXPECT_NEAR(stats_of(yaw).sigma, 0.5 * kDeg, 0.5 * kDeg * 0.05);
  EXPECT_NEAR(stats_of(gyro).sigma, 0.3 * kDeg, 0.3 * kDeg * 0.05);
  EXPECT_NEAR(stats_of(roll).mean, 0, 0.01 * kDeg);
}

TEST(SensorModel, GyroBiasWandersSlowlyAndStaysBounded) {
  SensorModel m(SensorConfig{});
  const BodyState truth = truth_at(2.0);
  core::VehicleState out;
  m.sample(0, truth, out);
  const Eigen::Vector3d b0 = m.gyro_bias();
  m.sample(10'000'000, truth, out);  // 10 ms later: barely moved
  EXPECT_LT((m.gyro_bias() - b0).norm(), 0.01 * kDeg);
  std::vector<double> bias;
  for (int i = 1; i <= 20000; ++i) {  // 20000 s at 1 Hz
    m.sample(i * 1'000'000'000LL, truth, out);
    bias.push_back(m.gyro_bias()[0]);
  }
  // Gauss-Markov: its spread stays near the stationary 0.05 deg/s.
  const auto s = stats_of(bias);
  EXPECT_GT(s.sigma, 0.03 * kDeg);
  EXPECT_LT(s.sigma, 0.07 * kDeg);
}

TEST(SensorModel, PositionSourceGivesNoisyTruthAtItsRate) {
  SensorModel m(SensorConfig{});
  const BodyState truth = truth_at(2.0);
  core::VehicleState out;
  std::vector<double> u, north;
  for (int i = 0; i < kN; ++i) {
    m.sample(i * 125'000'000LL, truth, out);  // 8 Hz
    ASSERT_TRUE(out.position_valid);
    ASSERT_TRUE(out.velocity_valid);
    u.push_back(out.velocity_body[0] - 0.2);
    north.push_back(out.position_ned[0] - 1.0);
  }
  EXPECT_NEAR(stats_of(u).sigma, 0.005, 0.005 * 0.05);
  EXPECT_NEAR(stats_of(north).sigma, 0.01, 0.01 * 0.05);
  // Held between DVL pings.
  const double held = out.velocity_body[0];
  m.sample((kN - 1) * 125'000'000LL + 60'000'000LL, truth, out);
  EXPECT_EQ(out.velocity_body[0], held);
}

TEST(SensorModel, WithoutAPositionSourceNothingIsValid) {
  SensorConfig c;
  c.position_source = false;
  SensorModel m(c);
  core::VehicleState out;
  out.position_valid = true;
  m.sample(0, truth_at(2.0), out);
  EXPECT_FALSE(out.position_valid);
  EXPECT_FALSE(out.velocity_valid);
}

TEST(SensorModel, InternalSensorsAndLeak) {
  SensorModel m(SensorConfig{});
  core::VehicleState out;
  m.sample(0, truth_at(2.0), out);
  EXPECT_NEAR(out.internal_pressure_pa, 101000, 20);
  EXPECT_NEAR(out.internal_temperature_c, 25, 0.1);
  EXPECT_FALSE(out.leak);
  m.set_leak(true);
  m.sample(1'000'000, truth_at(2.0), out);
  EXPECT_TRUE(out.leak);
}

TEST(SensorModel, SameSeedSameOutputOtherSeedOtherOutput) {
  auto run = [](std::uint64_t seed) {
    SensorConfig c;
    c.seed = seed;
    SensorModel m(c);
    std::vector<double> v;
    core::VehicleState out;
    for (int i = 0; i < 500; ++i) {
      m.sample(i * 2'500'000LL, truth_at(3.0), out);
      v.push_back(out.depth_m);
      v.push_back(out.rates_body[0]);
      v.push_back(out.attitude_wxyz[3]);
      v.push_back(out.position_ned[1]);
    }
    return v;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

TEST(SensorModel, ConfigValidationNamesTheField) {
  SensorConfig c;
  c.depth_sigma_m = -1;
  try {
    SensorModel m(c);
    FAIL() << "negative sigma accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("depth_sigma_m"), std::string::npos) << e.what();
  }
}
