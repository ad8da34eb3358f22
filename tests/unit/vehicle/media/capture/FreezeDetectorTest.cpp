// The frozen-picture rule in simulated time: a picture that does not follow a turning or moving
// vehicle freezes after freeze_s; a still vehicle's unchanged picture does not, unless the camera
// is a live sensor (static_s); a silent camera is left to the frame watchdog; a change thaws it.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "vehicle/media/capture/FrameSignature.hpp"
#include "vehicle/media/capture/FreezeDetector.hpp"

using scorpion::vehicle::image::I420View;
using scorpion::vehicle::media::capture::FrameSignature;
using scorpion::vehicle::media::capture::FreezeDetector;
using Change = FreezeDetector::Change;

namespace {
constexpr std::int64_t kTick = 200'000'000;  // the server looks five times a second

struct Sweep {
  FreezeDetector det;
  std::int64_t t = 0;
  std::uint64_t frames = 0;
  // One look after 200 ms in which 6 frames (30 fps) came, or none when silent.
  // A textured picture (a seabed in view) unless told otherwise.
  Change look(std::uint64_t signature, FreezeDetector::Pose pose, bool silent = false,
              double texture = 12.0) {
    t += kTick;
    if (!silent) frames += 6;
    return det.update(t, frames, FrameSignature{signature, texture}, pose);
  }
};

FreezeDetector::Pose heading(double deg) {
  FreezeDetector::Pose p;
  p.heading_deg = deg;
  return p;
}
}  // namespace

TEST(FreezeDetector, APictureThatDoesNotFollowATurnFreezesAfterThreeSeconds) {
  Sweep r;
  int froze_at = -1;
  for (int i = 0; i < 40; ++i) {
    // Turning at 10 deg/s (2 deg a look) while the picture stays the same.
    if (r.look(42, heading(2.0 * i)) == Change::kFroze) {
      froze_at = i;
      break;
    }
  }
  // The first look is the anchor; 3 s later (15 looks) the vehicle has turned 30 deg.
  EXPECT_EQ(froze_at, 15);
  EXPECT_TRUE(r.det.frozen());
  EXPECT_EQ(r.look(42, heading(100)), Change::kNone);  // said once
  EXPECT_EQ(r.look(43, heading(102)), Change::kThawed);
  EXPECT_FALSE(r.det.frozen());
}

TEST(FreezeDetector, AStillVehiclesUnchangedPictureIsNotFrozen) {
  Sweep r;
  for (int i = 0; i < 5 * 60; ++i) {  // a minute, turning 4 deg in all (under turn_deg)
    ASSERT_EQ(r.look(7, heading(i * 4.0 / 300)), Change::kNone) << i;
  }
  EXPECT_FALSE(r.det.frozen());
}

TEST(FreezeDetector, OpenWaterCannotShowAFreezeByMotion) {
  Sweep r;
  for (int i = 0; i < 5 * 30; ++i) {  // 30 s turning at 10 deg/s with nothing but blue in view
    ASSERT_EQ(r.look(8, heading(2.0 * i), false, /*texture=*/0.5), Change::kNone) << i;
  }
  EXPECT_FALSE(r.det.frozen());
  // The seabed comes into view (the same frozen picture cannot, but a live one would): a
  // textured picture that still does not follow the turn is frozen.
  Change c = Change::kNone;
  for (int i = 0; i < 20 && c == Change::kNone; ++i) c = r.look(8, heading(300.0 + 2 * i));
  EXPECT_EQ(c, Change::kFroze);
}

TEST(FreezeDetector, MovingDownOrAcrossCountsLikeTurning) {
  Sweep r;
  FreezeDetector::Pose p;
  Change c = Change::kNone;
  for (int i = 0; i < 16 && c == Change::kNone; ++i) {
    p.down_m = 0.03 * i;  // 0.15 m/s descent: 0.45 m after 3 s
    c = r.look(9, p);
  }
  EXPECT_EQ(c, Change::kFroze);
}

TEST(FreezeDetector, HeadingWrapsAroundNorth) {
  Sweep r;
  Change c = Change::kNone;
  // 358 -> 2 -> ... : the turn is 4 deg, not 356 deg, so nothing yet.
  EXPECT_EQ(r.look(5, heading(358)), Change::kNone);
  for (int i = 0; i < 20; ++i) c = r.look(5, heading(i % 2 == 0 ? 2 : -1));
  EXPECT_EQ(c, Change::kNone);
  EXPECT_FALSE(r.det.frozen());
}

TEST(FreezeDetector, ALiveSensorStillForTenSecondsIsHungEvenOnAStillVehicle) {
  FreezeDetector::Config cfg;
  cfg.static_s = 10.0;
  Sweep r{FreezeDetector(cfg)};
  int froze_at = -1;
  for (int i = 0; i < 80 && froze_at < 0; ++i) {
    if (r.look(11, heading(0)) == Change::kFroze) froze_at = i;
  }
  EXPECT_EQ(froze_at, 50);  // 10 s after the anchor
}

TEST(FreezeDetector, ASilentCameraIsTheWatchdogsBusinessNotAFreeze) {
  Sweep r;
  r.look(3, heading(0));
  for (int i = 1; i < 40; ++i) {
    ASSERT_EQ(r.look(3, heading(5.0 * i), /*silent=*/true), Change::kNone) << i;
  }
  EXPECT_FALSE(r.det.frozen());
}

TEST(FrameSignature, ChangesWithTheLumaOfThePicture) {
  const int w = 320, h = 180;
  std::vector<std::uint8_t> y(static_cast<std::size_t>(w * h), 100);
  std::vector<std::uint8_t> uv(static_cast<std::size_t>(w * h / 4), 128);
  I420View v{y.data(), uv.data(), uv.data(), w, w / 2, w / 2, w, h};
  const auto a = FrameSignature::of(v).hash;
  EXPECT_EQ(FrameSignature::of(v).hash, a);
  EXPECT_EQ(FrameSignature::of(v).texture, 0.0);  // a flat grey picture
  // One grey level of noise on one sample of the grid changes it.
  y[static_cast<std::size_t>((h / 36) * w + w / 64)] = 101;
  EXPECT_NE(FrameSignature::of(v).hash, a);
  // A picture shifted by a few pixels (the vehicle moved) changes it too.
  std::vector<std::uint8_t> ramp(static_cast<std::size_t>(w * h));
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      ramp[static_cast<std::size_t>(r * w + c)] = static_cast<std::uint8_t>(c / 2);
  I420View rv{ramp.data(), uv.data(), uv.data(), w, w / 2, w / 2, w, h};
  const auto before = FrameSignature::of(rv).hash;
  // The ramp climbs 5 levels between samples 10 columns apart.
  EXPECT_NEAR(FrameSignature::of(rv).texture, 5.0, 0.01);
  for (auto& px : ramp) px = static_cast<std::uint8_t>(px + 3);
  EXPECT_NE(FrameSignature::of(rv).hash, before);
  // Only the luma counts: a frozen sensor repeats all three planes anyway, and the colour
  // planes are half the reads for nothing.
  const auto luma_only = FrameSignature::of(rv).hash;
  std::fill(uv.begin(), uv.end(), 90);
  EXPECT_EQ(FrameSignature::of(rv).hash, luma_only);
}
