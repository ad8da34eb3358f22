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

TEST(ScenarioBehaviour, TheDownCameraHoldsAStationWithin10CmIn0_3MPerSOfCurrent) {
  // The figure: over the textured seabed, visual odometry alone (no DVL, no USBL),
  // the sweep's current with gusts; 60 s held (15-75 s), rendered 160 x 90 at 10 Hz.
  const auto r = ScenarioRunner(shipped("station_keep_visual")).run();
  std::printf(
      "visual station keeping, 60 s in 0.3 m/s: truth max %.3f m rms %.3f m, estimate "
      "max %.3f m, depth max %.3f m, yaw max %.2f deg, %lld frames (%lld trusted)\n",
      r.truth_horizontal_m.max(), r.truth_horizontal_m.rms(), r.control_horizontal_m.max(),
      r.depth_m.max(), r.yaw_deg.max(), static_cast<long long>(r.visual_frames),
      static_cast<long long>(r.visual_trusted_frames));
  EXPECT_EQ(r.held_fraction, 1.0);
  EXPECT_FALSE(r.has_alert("position_lost"));
  EXPECT_LT(r.truth_horizontal_m.max(), 0.1);
  EXPECT_GT(r.visual_frames, 740);
  EXPECT_EQ(r.visual_trusted_frames, r.visual_frames);
  EXPECT_LT(r.depth_m.max(), 0.05);
}

TEST(ScenarioBehaviour, AFeaturelessSeabedEndsVisualStationKeepingWithItsReason) {
  const auto r = ScenarioRunner(shipped("visual_bare_seabed")).run();
  bool in_time = false, says_why = false;
  for (const auto& a : r.alerts) {
    if (a.code != "position_lost") continue;
    in_time |= a.t_s >= 20 && a.t_s < 21.5;
    says_why |=
        a.message.find("too little texture for visual station keeping") != std::string::npos;
    std::printf("%.2f s %s: %s\n", a.t_s, a.code.c_str(), a.message.c_str());
  }
  EXPECT_TRUE(in_time);
  EXPECT_TRUE(says_why);
  EXPECT_EQ(r.final_mode, "depth_hold");
  EXPECT_TRUE(r.final_armed);
  EXPECT_EQ(r.held_fraction, 0.0);
  EXPECT_LT(r.depth_m.max(), 0.05);

  // Over a bare seabed from the start, station keeping is refused with the same reason.
  Scenario bare = shipped("visual_bare_seabed");
  bare.seabed = "bare";
  bare.events.pop_back();
  bare.duration_s = 3;
  bare.window_start_s = 0;
  bare.window_end_s = 3;
  const auto b = ScenarioRunner(bare).run();
  ASSERT_TRUE(b.was_refused("no_position"));
  bool refused_why = false;
  for (const auto& m : b.refused) {
    refused_why |= m.message.find("too little texture") != std::string::npos;
  }
  EXPECT_TRUE(refused_why);
  EXPECT_EQ(b.visual_trusted_frames, 0);
}
