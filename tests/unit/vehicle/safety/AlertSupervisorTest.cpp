// AlertSupervisor on hand-made readings: each rule raises with its code, severity and what to do,
// escalates, and clears; nothing fires on a healthy vehicle's noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "vehicle/core/Euler.hpp"
#include "vehicle/safety/AlertSupervisor.hpp"

using namespace scorpion::vehicle;
using safety::AlertChange;
using safety::AlertSeverity;
using safety::AlertSupervisor;
using safety::Level;

namespace {

constexpr std::int64_t kStep = 5'000'000;  // 200 Hz

struct Bench {
  AlertSupervisor sup{safety::SupervisorThresholds{}};
  core::VehicleState s;
  std::array<double, core::kMaxThrusters> cmd{};
  bool armed = false;
  bool feedback = true;
  double thrusters_a = 0;
  std::int64_t t = 0;
  std::vector<AlertChange> seen;
  std::mt19937_64 rng{7};
  std::normal_distribution<double> n{0.0, 1.0};

  Bench() {
    s.internal_pressure_pa = 101000;
    s.internal_temperature_c = 25;
    s.internal_humidity_pct = 35;
    s.bus_voltage_v = 11.9;
    s.bus_current_a = 2;
    s.depth_m = 3;
    s.thruster_count = 8;
  }
  // Runs for seconds at 200 Hz; the depth sensor's own noise (2 mm, 25 Hz) unless frozen.
  void run(double seconds, bool depth_live = true) {
    const int n_steps = static_cast<int>(seconds * 200);
    for (int i = 0; i < n_steps; ++i) {
      t += kStep;
      if (depth_live && (t / kStep) % 8 == 0) s.depth_m = 3 + 0.002 * n(rng);
      safety::SupervisorInput in;
      in.state = &s;
      in.armed = armed;
      in.thrust_feedback = feedback;
      in.thruster_count = 8;
      in.thrust_cmd_n = &cmd;
      in.thrusters_current_a = thrusters_a;
      for (const auto& c : sup.update(in, t)) seen.push_back(c);
    }
  }
  const AlertChange* last(const std::string& code) const {
    for (auto it = seen.rbegin(); it != seen.rend(); ++it) {
      if (it->code_str() == code) return &*it;
    }
    return nullptr;
  }
};

TEST(AlertSupervisor, AHealthyVehicleRaisesNothing) {
  Bench b;
  b.run(60);
  EXPECT_TRUE(b.seen.empty()) << b.seen.front().code_str() << ": " << b.seen.front().message_str();
}

TEST(AlertSupervisor, LeakIsCriticalAndSaysSurface) {
  Bench b;
  b.run(1);
  b.s.leak = true;
  b.run(0.01);
  const auto* a = b.last("leak");
  ASSERT_NE(a, nullptr);
  EXPECT_TRUE(a->active);
  EXPECT_EQ(a->severity, AlertSeverity::kCritical);
  EXPECT_NE(std::string(a->message_str()).find("surface"), std::string::npos);
  b.s.leak = false;
  b.run(0.01);
  EXPECT_FALSE(b.last("leak")->active);
}

TEST(AlertSupervisor, HullPressureRiseFromItsSealedValueWarnsThenIsCritical) {
  Bench b;
  b.run(1);
  b.s.internal_pressure_pa += 4000;
  b.run(0.01);
  ASSERT_NE(b.last("hull_pressure"), nullptr);
  EXPECT_EQ(b.last("hull_pressure")->severity, AlertSeverity::kWarning);
  b.s.internal_pressure_pa += 8000;
  b.run(0.01);
  EXPECT_EQ(b.last("hull_pressure")->severity, AlertSeverity::kCritical);
  EXPECT_NE(std::string(b.last("hull_pressure")->message_str()).find("12.0 kPa"),
            std::string::npos);
}

TEST(AlertSupervisor, HullTemperatureAndHumidity) {
  Bench b;
  b.s.internal_temperature_c = 47;
  b.s.internal_humidity_pct = 80;
  b.run(0.01);
  EXPECT_EQ(b.last("hull_temperature")->severity, AlertSeverity::kWarning);
  EXPECT_EQ(b.last("hull_humidity")->severity, AlertSeverity::kWarning);
  b.s.internal_temperature_c = 56;
  b.run(0.01);
  EXPECT_EQ(b.last("hull_temperature")->severity, AlertSeverity::kCritical);
  b.s.internal_temperature_c = 40;
  b.run(0.01);
  EXPECT_FALSE(b.last("hull_temperature")->active);
}

TEST(AlertSupervisor, LowVoltageNeedsToLastTheHoldTime) {
  Bench b;
  b.s.bus_voltage_v = 10.6;
  b.run(1.5);
  EXPECT_EQ(b.last("low_voltage"), nullptr);  // a hard manoeuvre's sag
  b.run(0.6);
  ASSERT_NE(b.last("low_voltage"), nullptr);
  EXPECT_EQ(b.last("low_voltage")->severity, AlertSeverity::kWarning);
  b.s.bus_voltage_v = 10.0;
  b.run(2.1);
  EXPECT_EQ(b.last("low_voltage")->severity, AlertSeverity::kCritical);
}

TEST(AlertSupervisor, CurrentTheThrustersDoNotExplainIsAShort) {
  Bench b;
  b.s.bus_current_a = 40;
  b.thrusters_a = 38;
  b.run(2);
  EXPECT_EQ(b.last("current_unexplained"), nullptr);
  b.s.bus_current_a = 63;
  b.run(1.1);
  ASSERT_NE(b.last("current_unexplained"), nullptr);
  EXPECT_NE(std::string(b.last("current_unexplained")->message_str()).find("25 A"),
            std::string::npos);
  b.s.bus_current_a = 160;
  b.thrusters_a = 150;
  b.run(1.1);
  EXPECT_EQ(b.last("over_current")->severity, AlertSeverity::kCritical);
}

TEST(AlertSupervisor, ADepthReadingThatNeverChangesIsFrozen) {
  Bench b;
  b.run(5);
  b.run(1.9, false);
  EXPECT_EQ(b.last("depth_frozen"), nullptr);
  b.run(0.2, false);
  ASSERT_NE(b.last("depth_frozen"), nullptr);
  EXPECT_TRUE(b.last("depth_frozen")->active);
  b.run(0.1);
  EXPECT_FALSE(b.last("depth_frozen")->active);
}

TEST(AlertSupervisor, NoisyDepthButNotAFastDive) {
  Bench b;
  // A fast but smooth descent at 1 m/s: no second-difference noise to speak of.
  for (int i = 0; i < 2000; ++i) {
    b.t += kStep;
    if (i % 8 == 0) b.s.depth_m = 3 + 1.0 * static_cast<double>(i) * 0.005 + 0.002 * b.n(b.rng);
    safety::SupervisorInput in;
    in.state = &b.s;
    for (const auto& c : b.sup.update(in, b.t)) b.seen.push_back(c);
  }
  EXPECT_EQ(b.last("depth_noisy"), nullptr);
  for (int i = 0; i < 400; ++i) {
    b.t += kStep;
    if (i % 8 == 0) b.s.depth_m = 13 + 0.3 * b.n(b.rng);
    safety::SupervisorInput in;
    in.state = &b.s;
    for (const auto& c : b.sup.update(in, b.t)) b.seen.push_back(c);
  }
  ASSERT_NE(b.last("depth_noisy"), nullptr);
  EXPECT_EQ(b.last("depth_noisy")->severity, AlertSeverity::kWarning);
}

TEST(AlertSupervisor, HeadingThatDriftsAgainstTheGyro) {
  Bench b;
  // Turning at 10 deg/s with gyro and AHRS agreeing: no alert.
  double yaw = 0;
  for (int i = 0; i < 2000; ++i) {
    yaw += 10 * 3.14159265358979 / 180 * 0.005;
    b.s.rates_body = {0, 0, 10 * 3.14159265358979 / 180};
    b.s.attitude_wxyz = core::quaternion_from_euler_zyx(0, 0, core::wrap_pi(yaw));
    b.run(0.005);
  }
  EXPECT_EQ(b.last("heading_drift"), nullptr);
  // Now the AHRS walks off at 30 deg/min while the gyro reads still.
  b.s.rates_body = {0, 0, 0};
  for (int i = 0; i < 4000 && b.last("heading_drift") == nullptr; ++i) {
    yaw += 0.5 * 3.14159265358979 / 180 * 0.005;
    b.s.attitude_wxyz = core::quaternion_from_euler_zyx(0, 0, core::wrap_pi(yaw));
    b.run(0.005);
  }
  ASSERT_NE(b.last("heading_drift"), nullptr);
  EXPECT_LT(b.t, std::int64_t{25'000'000'000});  // within ~10 s of the drift starting
}

TEST(AlertSupervisor, DvlSilenceAfterItHadLock) {
  Bench b;
  b.run(5);
  EXPECT_EQ(b.last("dvl_lost"), nullptr);  // never had a DVL: nothing to lose
  b.s.dvl_valid = true;
  b.run(1);
  b.s.dvl_valid = false;
  b.run(0.9);
  EXPECT_EQ(b.last("dvl_lost"), nullptr);
  b.run(0.2);
  ASSERT_NE(b.last("dvl_lost"), nullptr);
  EXPECT_TRUE(b.last("dvl_lost")->active);
  b.s.dvl_valid = true;
  b.run(0.01);
  EXPECT_FALSE(b.last("dvl_lost")->active);
}

TEST(AlertSupervisor, AThrusterThatDeliversNothingOrTooLittle) {
  Bench b;
  b.armed = true;
  b.cmd[3] = 20;
  b.s.thrust_n[3] = 20;
  b.run(2);
  EXPECT_EQ(b.last("thruster_3"), nullptr);
  b.s.thrust_n[3] = 9;  // 45 %
  b.run(1);
  ASSERT_NE(b.last("thruster_3"), nullptr);
  EXPECT_EQ(b.last("thruster_3")->severity, AlertSeverity::kWarning);
  b.s.thrust_n[3] = 0;
  b.run(1);
  EXPECT_EQ(b.last("thruster_3")->severity, AlertSeverity::kCritical);
  EXPECT_NE(std::string(b.last("thruster_3")->message_str()).find("disable it"), std::string::npos);
  // Not asked for thrust any more: the verdict stands (nothing to judge it by).
  b.cmd[3] = 0;
  b.run(2);
  EXPECT_TRUE(b.last("thruster_3")->active);
  b.cmd[3] = -20;
  b.s.thrust_n[3] = -20;
  b.run(1);
  EXPECT_FALSE(b.last("thruster_3")->active);
  // An autopilot that mixes for itself reports no delivered thrust: never judged.
  Bench a;
  a.feedback = false;
  a.armed = true;
  a.cmd[0] = 30;
  a.run(3);
  EXPECT_EQ(a.last("thruster_0"), nullptr);
}

}  // namespace
