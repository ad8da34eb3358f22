#include "vehicle/measure/Caliper.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "vehicle/image/LensPresets.hpp"

namespace scorpion::vehicle::measure {
namespace {

const image::CameraIntrinsics kWide = image::CameraIntrinsics::from_fov(
    640, 360, 102, image::LensPresets::pi_camera3_wide_flat_port());

// A segment on the plane z = distance facing the camera, through the true lens.
Segment on_plane(const image::CameraIntrinsics& k, Eigen::Vector2d a_m, Eigen::Vector2d b_m,
                 double distance_m) {
  Segment s;
  s.a_px = *k.project({a_m.x(), a_m.y(), distance_m});
  s.b_px = *k.project({b_m.x(), b_m.y(), distance_m});
  return s;
}

TEST(Caliper, ExactPointsGiveExactLengthsAnywhereInTheLens) {
  const Segment ref = on_plane(kWide, {-0.15, 0}, {0.15, 0}, 1.5);
  const Caliper c(kWide, ref, 0.30);
  EXPECT_NEAR(c.plane_distance_m(), 1.5, 1e-9);
  // A 0.4 m target out at the corner of the picture, where the barrel is strongest.
  const Segment t = on_plane(kWide, {1.1, 0.5}, {1.5, 0.5}, 1.5);
  EXPECT_NEAR(c.measure(t).length_m, 0.40, 1e-9);
}

TEST(Caliper, WithoutUndoingTheLensACornerLengthIsWellOff) {
  const Segment ref = on_plane(kWide, {-0.15, 0}, {0.15, 0}, 1.5);
  const Segment t = on_plane(kWide, {1.1, 0.5}, {1.5, 0.5}, 1.5);
  image::CameraIntrinsics pinhole = kWide;
  pinhole.distortion = {};
  const double naive = Caliper(pinhole, ref, 0.30).measure(t).length_m;
  // The barrel squeezes the edges: the naive length is more than 5 % short.
  EXPECT_LT(naive, 0.40 * 0.95);
}

TEST(Caliper, TheErrorGrowsWithClickNoiseAndObliquity) {
  Segment ref = on_plane(kWide, {-0.15, 0}, {0.15, 0}, 1.5);
  const Segment t = on_plane(kWide, {0.3, 0.2}, {0.7, 0.2}, 1.5);
  const Length flat = Caliper(kWide, ref, 0.30, 0).measure(t);
  const Length tilted = Caliper(kWide, ref, 0.30, 20).measure(t);
  EXPECT_NEAR(flat.obliquity_m, 0, 1e-12);
  EXPECT_GT(tilted.obliquity_m, 0.01 * 0.40);
  EXPECT_GT(tilted.sigma_m, flat.sigma_m);
  ref.sigma_a_px = ref.sigma_b_px = 3;
  EXPECT_GT(Caliper(kWide, ref, 0.30, 0).measure(t).scale_m, 2.5 * flat.scale_m);
  // One pixel on a ~0.3 m reference a 1.5 m off: the error is about a percent, as expected.
  EXPECT_GT(flat.sigma_m / flat.length_m, 0.003);
  EXPECT_LT(flat.sigma_m / flat.length_m, 0.03);
}

TEST(Caliper, DistanceFromAKnownSize) {
  const Segment s = on_plane(kWide, {0.5, -0.15}, {0.5, 0.15}, 2.0);
  EXPECT_NEAR(Caliper::distance_from_size(kWide, s.a_px, s.b_px, 0.30), 2.0, 1e-9);
}

TEST(Caliper, RefusesAReferenceThatGivesNoScale) {
  Segment tiny;
  tiny.a_px = {100, 100};
  tiny.b_px = {102, 100};
  EXPECT_THROW(Caliper(kWide, tiny, 0.3), std::invalid_argument);
  const Segment ok = on_plane(kWide, {-0.15, 0}, {0.15, 0}, 1.5);
  EXPECT_THROW(Caliper(kWide, ok, 0), std::invalid_argument);
  EXPECT_THROW(Caliper(kWide, ok, NAN), std::invalid_argument);
  EXPECT_THROW(Caliper(kWide, ok, 0.3, 85), std::invalid_argument);
}

}  // namespace
}  // namespace scorpion::vehicle::measure
