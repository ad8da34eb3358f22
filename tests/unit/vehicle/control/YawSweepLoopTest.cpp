// The photosphere's yaw sweep through the vehicle rig (ControlLoop and SimBackend) on a
// ManualClock: a full turn at 5 deg/s in a 0.2 m/s current with the position held, the pilot's
// abort, the pilot's sticks winning, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "vehicle/core/Euler.hpp"
#include "vehicle/rig/VehicleRig.hpp"

using namespace scorpion::vehicle;
using control::ControlCommand;
using control::ControlEvent;
using control::ControlMode;
using control::YawSweep;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

class Rig {
 public:
  explicit Rig(const std::string& profile = "dvl", std::array<double, 3> current = {0.2, 0, 0}) {
    rig::RigConfig c;
    c.sim.initial_depth_m = 3.0;
    c.sim.seabed_depth_m = 30;
    c.sim.sensor_profile = profile;
    c.sim.current_ned = current;
    c.sim.gust_sigma_m_s = 0.05;
    rig_ = std::make_unique<rig::VehicleRig>(c, std::make_unique<core::ManualClock>(1'000'000'000));
    rig_->configure();
  }
  // One 5 ms cycle with the sticks at yaw (left stick X, axis 0).
  void step(double yaw_stick = 0) {
    ControlCommand in;
    in.kind = ControlCommand::Kind::kInput;
    in.input.seq = ++seq_;
    in.input.t_rx_mono_ns = rig_->manual_clock()->now_mono_ns();
    in.input.axis_count = 4;
    in.input.axes[0] = yaw_stick;
    ASSERT_TRUE(rig_->loop().submit(in));
    rig_->manual_clock()->advance_ns(5'000'000);
    rig_->loop().step();
  }
  void run(double s, double yaw_stick = 0) {
    for (int i = 0; i < static_cast<int>(s * 200); ++i) step(yaw_stick);
  }
  std::uint64_t command(ControlCommand::Kind k, ControlMode m = ControlMode::kManual) {
    ControlCommand c;
    c.kind = k;
    c.mode = m;
    c.id = ++ids_;
    EXPECT_TRUE(rig_->loop().submit(c));
    return c.id;
  }
  std::vector<ControlEvent> events() {
    std::vector<ControlEvent> out;
    while (cursor_ < rig_->loop().events().head()) {
      ControlEvent e;
      if (rig_->loop().events().read(++cursor_, e)) out.push_back(e);
    }
    return out;
  }
  control::ControlSnapshot snap() const {
    control::ControlSnapshot s;
    rig_->loop().snapshots().read(s);
    return s;
  }
  double heading() const { return core::euler_zyx_from_quaternion(snap().state.attitude_wxyz)[2]; }
  Eigen::Vector2d position() { return rig_->sim()->truth().position_ned.head<2>(); }
  void armed_and_holding() {
    run(0.5);
    command(ControlCommand::Kind::kArm);
    run(1.0);
    command(ControlCommand::Kind::kSetMode, ControlMode::kStationKeep);
    run(10.0);  // settled in the current
  }

 private:
  std::unique_ptr<rig::VehicleRig> rig_;
  std::int64_t seq_ = 0;
  std::uint64_t ids_ = 0;
  std::uint64_t cursor_ = 0;
};

const ControlEvent* result_of(const std::vector<ControlEvent>& ev, std::uint64_t id) {
  for (const auto& e : ev) {
    if (e.kind == ControlEvent::Kind::kCommandResult && e.command_id == id) return &e;
  }
  return nullptr;
}

YawSweep::State state(const control::ControlSnapshot& s) {
  return static_cast<YawSweep::State>(s.sweep_state);
}

}  // namespace

TEST(YawSweepLoop, TurnsAFullCircleWhileStationKeepingHoldsThePosition) {
  Rig rig;
  rig.armed_and_holding();
  const Eigen::Vector2d held = rig.position();
  const auto id = rig.command(ControlCommand::Kind::kStartSweep);
  rig.run(0.01);
  const auto ev = rig.events();
  ASSERT_NE(result_of(ev, id), nullptr);
  EXPECT_TRUE(result_of(ev, id)->ok) << result_of(ev, id)->message_str();
  double worst = 0, turned = 0, last = rig.heading(), seconds = 0;
  int frames = rig.snap().sweep_frames_due;
  std::vector<double> grab_headings{last};
  while (state(rig.snap()) == YawSweep::State::kRunning && seconds < 120) {
    rig.run(0.1);
    seconds += 0.1;
    worst = std::max(worst, (rig.position() - held).norm());
    turned += core::wrap_pi(rig.heading() - last);
    last = rig.heading();
    if (rig.snap().sweep_frames_due > frames) {
      frames = rig.snap().sweep_frames_due;
      grab_headings.push_back(rig.heading());
    }
  }
  const auto s = rig.snap();
  EXPECT_EQ(state(s), YawSweep::State::kDone);
  EXPECT_EQ(s.sweep_frames_due, 36);
  EXPECT_EQ(s.sweep_frame_count, 36);
  EXPECT_DOUBLE_EQ(s.sweep_progress, 1.0);
  EXPECT_EQ(s.mode, ControlMode::kStationKeep);
  // 350 deg at 5 deg/s: about 70 s, and the vehicle really turned that far.
  EXPECT_NEAR(turned, 350 * kDeg, 3 * kDeg);
  EXPECT_GT(seconds, 68);
  EXPECT_LT(seconds, 80);
  // A frame every 10 deg of measured heading (sampled here every 0.1 s, and the heading
  // carries the AHRS's noise: within 2 deg).
  for (std::size_t k = 1; k < grab_headings.size(); ++k) {
    EXPECT_NEAR(core::wrap_pi(grab_headings[k] - grab_headings[k - 1]), 10 * kDeg, 2 * kDeg)
        << "frame " << k;
  }
  // Station keeping held the position through the turn in the 0.2 m/s current.
  EXPECT_LT(worst, 0.25);
  std::printf("sweep: %.1f s, turned %.1f deg (sweep %.1f), position held within %.3f m\n", seconds,
              turned / kDeg, s.sweep_turned_rad / kDeg, worst);
}

TEST(YawSweepLoop, ThePilotAbortsAndTheHeadingStops) {
  Rig rig;
  rig.armed_and_holding();
  rig.command(ControlCommand::Kind::kStartSweep);
  rig.run(8);
  EXPECT_EQ(state(rig.snap()), YawSweep::State::kRunning);
  EXPECT_GT(rig.snap().sweep_turned_rad, 25 * kDeg);
  const auto id = rig.command(ControlCommand::Kind::kAbortSweep);
  rig.run(0.01);
  const auto ev = rig.events();
  ASSERT_NE(result_of(ev, id), nullptr);
  EXPECT_TRUE(result_of(ev, id)->ok);
  EXPECT_EQ(state(rig.snap()), YawSweep::State::kAborted);
  EXPECT_STREQ(rig.snap().sweep_reason.data(), "pilot_abort");
  rig.run(3);  // the yaw loop settles on the held heading
  const double h = rig.heading();
  rig.run(5);
  // Still sweeping it would have turned 25 deg; held, it moves by the AHRS noise only.
  EXPECT_LT(std::abs(core::wrap_pi(rig.heading() - h)), 3 * kDeg);
  // Nothing left to abort.
  const auto again = rig.command(ControlCommand::Kind::kAbortSweep);
  rig.run(0.01);
  const auto ev2 = rig.events();
  ASSERT_NE(result_of(ev2, again), nullptr);
  EXPECT_FALSE(result_of(ev2, again)->ok);
}

TEST(YawSweepLoop, ThePilotsSticksWin) {
  Rig rig;
  rig.armed_and_holding();
  rig.command(ControlCommand::Kind::kStartSweep);  // clockwise
  rig.run(5);
  ASSERT_EQ(state(rig.snap()), YawSweep::State::kRunning);
  // The pilot yaws the other way: the sweep ends at once and the vehicle turns as told.
  rig.step(-0.8);
  EXPECT_EQ(state(rig.snap()), YawSweep::State::kAborted);
  EXPECT_STREQ(rig.snap().sweep_reason.data(), "pilot_stick");
  const double h = rig.heading();
  rig.run(2, -0.8);
  EXPECT_LT(core::wrap_pi(rig.heading() - h), -20 * kDeg);
}

TEST(YawSweepLoop, RefusedDisarmedOrWithoutAPosition) {
  Rig rig;
  rig.run(0.5);
  auto id = rig.command(ControlCommand::Kind::kStartSweep);
  rig.run(0.01);
  auto ev = rig.events();
  ASSERT_NE(result_of(ev, id), nullptr);
  EXPECT_EQ(result_of(ev, id)->code_str(), "not_armed");
  Rig blind("none");
  blind.run(0.5);
  blind.command(ControlCommand::Kind::kArm);
  blind.run(0.5);
  id = blind.command(ControlCommand::Kind::kStartSweep);
  blind.run(0.01);
  ev = blind.events();
  ASSERT_NE(result_of(ev, id), nullptr);
  EXPECT_EQ(result_of(ev, id)->code_str(), "no_position");
  EXPECT_EQ(state(blind.snap()), YawSweep::State::kIdle);
}
