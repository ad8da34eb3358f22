#include "vehicle/control/YawSweep.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "vehicle/core/Euler.hpp"

namespace scorpion::vehicle::control {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A vehicle that follows its heading setpoint with a first-order lag.
struct Follower {
  double heading = 0;
  void step(double setpoint, double dt) {
    heading = core::wrap_pi(heading + 2.0 * core::wrap_pi(setpoint - heading) * dt);
  }
};

TEST(YawSweep, TurnsAFullTurnAndAsksForAFrameEveryStep) {
  YawSweep sweep;
  Follower v{170 * kDeg};
  ASSERT_TRUE(sweep.start({}, v.heading));
  EXPECT_EQ(sweep.frames_due(), 1);  // the first frame, where it starts
  EXPECT_EQ(sweep.frame_count(), 36);
  std::vector<double> at;  // measured turn at each new frame
  int seen = 1;
  double t = 0;
  while (sweep.running() && t < 200) {
    v.step(sweep.update(v.heading, 0.01), 0.01);
    if (sweep.frames_due() > seen) {
      seen = sweep.frames_due();
      at.push_back(sweep.turned_rad());
    }
    t += 0.01;
  }
  EXPECT_EQ(sweep.state(), YawSweep::State::kDone);
  EXPECT_EQ(sweep.frames_due(), 36);
  ASSERT_EQ(at.size(), 35U);
  for (std::size_t k = 0; k < at.size(); ++k) EXPECT_NEAR(at[k], (k + 1) * 10 * kDeg, 0.2 * kDeg);
  // 350 deg at 5 deg/s, a little more for the lag.
  EXPECT_GT(t, 70);
  EXPECT_LT(t, 75);
  EXPECT_DOUBLE_EQ(sweep.progress(), 1.0);
}

TEST(YawSweep, WaitsForAVehicleThatCannotTurn) {
  YawSweep sweep;
  ASSERT_TRUE(sweep.start({}, 0.0));
  double sp = 0;
  for (int i = 0; i < 10000; ++i) sp = sweep.update(0.0, 0.01);  // stuck at heading 0
  // The setpoint stops a step ahead instead of winding up.
  EXPECT_NEAR(sp, 10 * kDeg, 1e-9);
  EXPECT_TRUE(sweep.running());
  EXPECT_EQ(sweep.frames_due(), 1);
}

TEST(YawSweep, TurnsTheOtherWayWithANegativeRate) {
  YawSweep sweep;
  Follower v{0};
  YawSweepConfig c;
  c.rate_rad_s = -10 * kDeg;
  c.step_rad = 30 * kDeg;
  ASSERT_TRUE(sweep.start(c, 0));
  for (int i = 0; i < 200; ++i) v.step(sweep.update(v.heading, 0.01), 0.01);
  EXPECT_LT(v.heading, -10 * kDeg);
  EXPECT_GT(sweep.turned_rad(), 10 * kDeg);
}

TEST(YawSweep, AbortsWithTheReasonAndRefusesBadSettings) {
  YawSweep sweep;
  ASSERT_TRUE(sweep.start({}, 0));
  sweep.abort("pilot_stick");
  EXPECT_EQ(sweep.state(), YawSweep::State::kAborted);
  EXPECT_EQ(sweep.reason(), "pilot_stick");
  EXPECT_DOUBLE_EQ(sweep.update(0.3, 0.01), 0.3);  // holds nothing of its own any more
  YawSweepConfig fast;
  fast.rate_rad_s = 45 * kDeg;
  EXPECT_FALSE(sweep.start(fast, 0));
  YawSweepConfig tiny;
  tiny.step_rad = 0.1 * kDeg;
  EXPECT_FALSE(sweep.start(tiny, 0));
  EXPECT_FALSE(sweep.start({}, std::nan("")));
  EXPECT_EQ(to_string(YawSweep::State::kDone), "done");
}

}  // namespace
}  // namespace scorpion::vehicle::control
