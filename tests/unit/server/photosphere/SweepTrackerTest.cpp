// SweepTracker: which of the loop's sweeps is ours, when a frame is grabbed, how it ended.
#include "server/photosphere/SweepTracker.hpp"

#include <gtest/gtest.h>

#include <numbers>

using scorpion::server::photosphere::SweepTracker;

namespace {
SweepTracker::Sample sample(std::uint32_t id, std::uint8_t state, int due, double turned_deg = 0) {
  SweepTracker::Sample s;
  s.sweep_id = id;
  s.state = state;
  s.frames_due = due;
  s.frame_count = 36;
  s.turned_rad = turned_deg * std::numbers::pi / 180;
  s.progress = turned_deg / 350;
  return s;
}
}  // namespace

TEST(SweepTracker, WaitsForItsOwnSweepThenOwesAPicturePerFrameDue) {
  SweepTracker t(4);
  // The previous sweep (id 4, done) is still in the snapshot: not ours, nothing grabbed.
  EXPECT_EQ(0, t.update(sample(4, 2, 36)));
  EXPECT_EQ(t.state(), SweepTracker::State::kWaiting);
  // Ours starts with its first frame due at once.
  EXPECT_EQ(1, t.update(sample(5, 1, 1)));
  EXPECT_EQ(t.state(), SweepTracker::State::kRunning);
  EXPECT_EQ(0, t.update(sample(5, 1, 1, 4)));
  EXPECT_EQ(1, t.update(sample(5, 1, 2, 10.2)));
  EXPECT_NEAR(t.turned_deg(), 10.2, 1e-9);
  EXPECT_EQ(t.frame_count(), 36);
  // Two frames came due between looks: both are owed a picture.
  EXPECT_EQ(t.update(sample(5, 1, 4, 30.5)), 2);
  EXPECT_EQ(t.update(sample(5, 1, 4, 31)), 0);
  EXPECT_EQ(t.frames_due(), 4);
}

TEST(SweepTracker, TheLastFrameIsGrabbedInTheCycleTheSweepIsDone) {
  SweepTracker t(0);
  EXPECT_EQ(1, t.update(sample(1, 1, 1)));
  EXPECT_EQ(34, t.update(sample(1, 1, 35, 340)));
  EXPECT_EQ(1, t.update(sample(1, 2, 36, 350)));
  EXPECT_TRUE(t.finished());
  EXPECT_EQ(t.state(), SweepTracker::State::kDone);
  EXPECT_EQ(0, t.update(sample(1, 2, 36, 350)));  // nothing after the end
}

TEST(SweepTracker, AnAbortEndsItWithTheLoopsReasonAndNoGrab) {
  SweepTracker t(0);
  EXPECT_EQ(1, t.update(sample(1, 1, 1)));
  auto s = sample(1, 3, 2, 12);
  s.reason = "pilot_stick";
  EXPECT_EQ(0, t.update(s));
  EXPECT_EQ(t.state(), SweepTracker::State::kAborted);
  EXPECT_EQ(t.reason(), "pilot_stick");
}

TEST(SweepTracker, AnotherSweepReplacingOursEndsIt) {
  SweepTracker t(0);
  EXPECT_EQ(1, t.update(sample(1, 1, 1)));
  EXPECT_EQ(0, t.update(sample(2, 1, 1)));
  EXPECT_EQ(t.state(), SweepTracker::State::kAborted);
  EXPECT_EQ(t.reason(), "replaced");
}

TEST(SweepTracker, AnIdleLoopIsNotASweep) {
  SweepTracker t(0);
  EXPECT_EQ(0, t.update(sample(0, 0, 0)));
  EXPECT_EQ(0, t.update(sample(7, 0, 0)));  // an id with no sweep running: still waiting
  EXPECT_EQ(t.state(), SweepTracker::State::kWaiting);
}
