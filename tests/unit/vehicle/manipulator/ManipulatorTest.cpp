#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "vehicle/manipulator/AxisController.hpp"
#include "vehicle/manipulator/ContinuousAngle.hpp"
#include "vehicle/manipulator/Manipulator.hpp"
#include "vehicle/manipulator/ManipulatorLayouts.hpp"
#include "vehicle/sim/arm/SimArm.hpp"

using namespace scorpion::vehicle::manipulator;
using scorpion::vehicle::sim::arm::SimArm;

namespace {

constexpr double kDt = 0.01;  // the 100 Hz manipulator loop
constexpr std::int64_t kDeadManNs = 300'000'000;

// Runs an arm and its simulation together for `seconds`, the operator sending `cmds` each step
// (or nothing when `operator_present` is false).
struct Rig {
  Manipulator arm;
  SimArm sim;
  std::int64_t t_ns = 0;
  explicit Rig(std::vector<AxisSpec> axes) : arm("stinger", axes, kDeadManNs), sim(axes) {}
  void run(const std::vector<double>& cmds, double seconds, bool operator_present = true) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i) {
      if (operator_present) arm.command(cmds, t_ns);
      const auto duties = arm.step(t_ns, kDt, sim.feedback());
      sim.step(duties, kDt);
      t_ns += static_cast<std::int64_t>(kDt * 1e9);
    }
  }
};

}  // namespace

TEST(ContinuousAngle, CountsTurnsAcrossTheWrap) {
  ContinuousAngle a;
  double truth = 0;
  for (int i = 0; i < 400; ++i) {
    truth += 0.1;
    a.update(std::remainder(truth, 2 * std::numbers::pi));
  }
  EXPECT_NEAR(a.angle(), 40.0, 1e-9);
  EXPECT_EQ(a.turns(), 6);
  for (int i = 0; i < 800; ++i) {
    truth -= 0.1;
    a.update(std::remainder(truth, 2 * std::numbers::pi));
  }
  EXPECT_NEAR(a.angle(), -40.0, 1e-9);
  EXPECT_EQ(a.turns(), -6);
}

TEST(AxisController, RampsAndRejectsNaN) {
  AxisController c(stinger_axes()[0]);  // shoulder: 0.6 rad/s, 2 rad/s^2
  double duty = 0;
  for (int i = 0; i < 10; ++i) duty = c.step(1.0, kDt, {0.0, 0.0});
  EXPECT_NEAR(c.velocity_ref(), 0.2, 1e-9);  // 0.1 s at 2 rad/s^2
  EXPECT_NEAR(duty, 0.2 / 0.6, 1e-9);
  for (int i = 0; i < 100; ++i) c.step(std::numeric_limits<double>::quiet_NaN(), kDt, {0.0, 0.0});
  EXPECT_EQ(c.velocity_ref(), 0.0);
  EXPECT_EQ(c.state(), AxisState::kIdle);
}

TEST(AxisController, TapersNearAndStopsAtTheSoftLimit) {
  AxisController c(stinger_axes()[0]);  // limits +-1.2, slow zone 0.24 rad
  for (int i = 0; i < 100; ++i) c.step(1.0, kDt, {0.0, 0.0});
  EXPECT_NEAR(c.velocity_ref(), 0.6, 1e-9);
  c.step(1.0, kDt, {1.08, 0.0});  // half-way into the slow zone: 0.1 + 0.9 * 0.5 = 55 %
  EXPECT_NEAR(c.velocity_ref(), 0.6 * 0.55, 1e-9);
  EXPECT_EQ(c.step(1.0, kDt, {1.2, 0.0}), 0.0);
  EXPECT_EQ(c.state(), AxisState::kAtLimit);
  EXPECT_LT(c.step(-1.0, kDt, {1.2, 0.0}), 0.0);  // away from the limit is allowed
}

TEST(Stinger, ShoulderStaysInsideItsLimits) {
  Rig r(stinger_axes());
  r.run({1, 0, 0, 0}, 6.0);
  const auto& s = r.arm.status()[0];
  EXPECT_EQ(s.state, AxisState::kAtLimit);
  EXPECT_GT(s.position, 1.15);
  EXPECT_LE(s.position, 1.2 + 0.01);
}

TEST(Stinger, WristTurnsWithoutLimitAndCountsTurns) {
  Rig r(stinger_axes());
  r.run({0, 0, 1, 0}, 10.0);
  const auto& w = r.arm.status()[2];
  // Open-loop speed through the duty: close to 3 rad/s once ramped (the motor's back-EMF and
  // friction take some), so about 4-5 turns in 10 s, none lost to the encoder's wrap.
  // The status is from the last feedback, one 10 ms step behind the simulation.
  EXPECT_NEAR(w.position, r.sim.axis(2).position(), 0.05);
  EXPECT_GT(w.position, 25.0);
  EXPECT_EQ(w.turns, static_cast<int>(w.position / (2 * std::numbers::pi)));
  EXPECT_GE(w.turns, 4);
}

TEST(Stinger, GripsAnObjectAndHoldsIt) {
  Rig r(stinger_axes());
  r.sim.set_object(0.03);  // a 30 mm pipe between the jaws (they start 40 mm open)
  r.run({0, 0, 0, -1}, 2.0);
  const auto& g = r.arm.status()[3];
  EXPECT_EQ(g.state, AxisState::kHolding);
  EXPECT_NEAR(r.sim.axis(3).position(), 0.03, 1e-6);
  const double hold_force = r.sim.axis(3).jaw_force_n();
  EXPECT_GT(hold_force, 50.0);
  EXPECT_NEAR(g.duty, -stinger_axes()[3].hold_duty, 1e-12);
  // The operator lets go of the stick: the grip stays, so does the force.
  r.run({0, 0, 0, 0}, 1.0);
  EXPECT_EQ(r.arm.status()[3].state, AxisState::kHolding);
  EXPECT_NEAR(r.sim.axis(3).jaw_force_n(), hold_force, 1e-6);
  // Opening releases.
  r.run({0, 0, 0, 1}, 0.5);
  EXPECT_EQ(r.arm.status()[3].state, AxisState::kMoving);
  EXPECT_GT(r.sim.axis(3).position(), 0.032);
  EXPECT_EQ(r.sim.axis(3).jaw_force_n(), 0.0);
}

TEST(Stinger, ClosingOnNothingIsNotAGrip) {
  Rig r(stinger_axes());
  r.run({0, 0, 0, -1}, 0.5);  // closing in free water: low current
  EXPECT_EQ(r.arm.status()[3].state, AxisState::kMoving);
  EXPECT_LT(r.arm.status()[3].current_a, 2.5);
}

TEST(Stinger, DeadManStopsTheArmButKeepsTheGrip) {
  Rig r(stinger_axes());
  r.sim.set_object(0.03);
  r.run({0, 0, 0, -1}, 2.0);
  ASSERT_EQ(r.arm.status()[3].state, AxisState::kHolding);
  r.run({0.8, 0, 0.5, 0}, 1.0);
  const double moving = r.sim.axis(0).output_velocity();
  EXPECT_GT(moving, 0.3);
  r.run({}, 1.0, /*operator_present=*/false);  // the operator's input stops
  EXPECT_TRUE(r.arm.input_stale(r.t_ns));
  EXPECT_EQ(r.arm.status()[0].duty, 0.0);
  EXPECT_EQ(r.arm.status()[2].duty, 0.0);
  EXPECT_NEAR(r.sim.axis(0).output_velocity(), 0.0, 1e-3);
  EXPECT_EQ(r.arm.status()[3].state, AxisState::kHolding);
}

TEST(Manipulator, RejectsMalformedCommands) {
  Manipulator p("pincer", pincer_axes(), kDeadManNs);
  EXPECT_FALSE(p.command({0.5, 0.5}, 0));
  EXPECT_FALSE(p.command({std::numeric_limits<double>::infinity()}, 0));
  EXPECT_FALSE(p.command({1.5}, 0));
  EXPECT_TRUE(p.input_stale(0));
  EXPECT_TRUE(p.command({-0.5}, 0));
  EXPECT_FALSE(p.input_stale(100'000'000));
}
