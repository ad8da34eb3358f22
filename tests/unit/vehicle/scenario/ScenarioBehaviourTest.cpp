// The shipped scenarios that are not part of the sweep, run through the real loop: what a
// pilot would see.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "vehicle/scenario/ScenarioRunner.hpp"

using namespace scorpion::vehicle::scenario;

namespace {

Scenario shipped(const std::string& name) {
  return load_scenario_file(std::string(SCORPION_SCENARIOS_DIR) + "/" + name + ".json");
}

}  // namespace

TEST(ScenarioBehaviour, AUsblBiasShiftsTheHeldTruePositionByTheBias) {
  const Scenario biased = shipped("station_keep_usbl_bias");
  ASSERT_DOUBLE_EQ(biased.usbl_bias_ned[0], 0.1);
  Scenario unbiased = biased;
  unbiased.usbl_bias_ned = {0, 0, 0};
  const auto a = ScenarioRunner(biased).run();
  const auto b = ScenarioRunner(unbiased).run();
  // Same seed, same sea: the only difference is the bias, and the vehicle moves by it
  // (south: it holds the fixes, which read 0.1 m north of the truth).
  const double shift_n = a.truth_mean_offset_ne_m[0] - b.truth_mean_offset_ne_m[0];
  const double shift_e = a.truth_mean_offset_ne_m[1] - b.truth_mean_offset_ne_m[1];
  std::printf("USBL bias 0.1 m north: held truth moved %.4f m north, %.4f m east\n", shift_n,
              shift_e);
  EXPECT_NEAR(shift_n, -0.1, 0.01);
  EXPECT_NEAR(shift_e, 0.0, 0.01);
  EXPECT_GT(a.usbl_accepted, 250u);
}

TEST(ScenarioBehaviour, StationKeepingIsRefusedWithoutAPositionSource) {
  const auto r = ScenarioRunner(shipped("no_position_refused")).run();
  EXPECT_TRUE(r.was_refused("no_position"));
  EXPECT_EQ(r.final_mode, "depth_hold");
  EXPECT_TRUE(r.final_armed);
  EXPECT_EQ(r.held_fraction, 0.0);
  EXPECT_LT(r.depth_m.max(), 0.03);
}

TEST(ScenarioBehaviour, LosingTheDvlFallsBackToDepthHoldWithAWarning) {
  const auto r = ScenarioRunner(shipped("position_lost_fallback")).run();
  EXPECT_TRUE(r.has_alert("position_lost"));
  bool in_time = false;
  for (const auto& a : r.alerts)
    in_time |= a.code == "position_lost" && a.t_s >= 60 && a.t_s < 61.5;
  EXPECT_TRUE(in_time);
  EXPECT_EQ(r.final_mode, "depth_hold");
  EXPECT_TRUE(r.final_armed);
  EXPECT_EQ(r.held_fraction, 0.0);
  EXPECT_LT(r.depth_m.max(), 0.03);
}

TEST(ScenarioBehaviour, ThePilotMovesTheHeldPositionWithTheSticks) {
  std::vector<TraceRow> rows;
  const auto r = ScenarioRunner(shipped("pilot_repositions")).run(&rows);
  // Facing east: forward stick moves the setpoint east by 0.2 m/s x 5 s.
  const TraceRow& last = rows.back();
  EXPECT_NEAR(last.setpoint_ned_m[1], rows[50].setpoint_ned_m[1] + 1.0, 0.05);
  EXPECT_NEAR(last.setpoint_ned_m[0], rows[50].setpoint_ned_m[0], 0.01);
  EXPECT_LT(r.truth_horizontal_m.max(), 0.05);  // and holds there once released
  EXPECT_DOUBLE_EQ(r.held_fraction, 1.0);
}

TEST(ScenarioBehaviour, AThrusterDyingMidDiveIsSurvivedAndDisablingItRestoresTheHold) {
  std::vector<TraceRow> rows;
  const auto r = ScenarioRunner(shipped("thruster_dies_mid_dive")).run(&rows);
  EXPECT_TRUE(r.has_alert("thruster_disabled"));
  // The supervisor saw thruster 1 deliver nothing before the pilot took it out.
  bool found = false;
  for (const auto& a : r.alerts) {
    if (a.code == "thruster_1" && a.message.find("delivers no thrust") != std::string::npos) {
      found = true;
      EXPECT_GT(a.t_s, 40.5);
      EXPECT_LT(a.t_s, 45.0);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_DOUBLE_EQ(r.held_fraction, 1.0);
  EXPECT_LT(r.truth_horizontal_m.max(), 0.15);
  EXPECT_LT(r.depth_m.max(), 0.03);
}

TEST(ScenarioBehaviour, ALeakAtDepthIsAlertedInTheOrderThePilotSeesIt) {
  const auto r = ScenarioRunner(shipped("leak_at_depth")).run();
  double leak = -1, humidity = -1, pressure = -1;
  for (const auto& a : r.alerts) {
    if (a.code == "leak" && leak < 0) leak = a.t_s;
    if (a.code == "hull_humidity" && humidity < 0) humidity = a.t_s;
    if (a.code == "hull_pressure" && pressure < 0) pressure = a.t_s;
  }
  // Probe wet at 11 s, debounced 200 ms; humidity past 70 % and +3 kPa come later.
  EXPECT_NEAR(leak, 11.2, 0.02);
  EXPECT_GT(humidity, leak);
  EXPECT_NEAR(pressure, 10 + 3000.0 / 200, 0.1);
  EXPECT_TRUE(r.final_armed);  // the pilot decides; no automatic response by default
}
