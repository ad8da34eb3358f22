#include "vehicle/measure/SizeRanger.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "vehicle/image/LensPresets.hpp"

namespace scorpion::vehicle::measure {
namespace {

const image::CameraIntrinsics kWide = image::CameraIntrinsics::from_fov(
    640, 360, 102, image::LensPresets::pi_camera3_wide_flat_port());

// A square plate of the given side, its centre at `centre` (camera frame), turned by `tilt`
// about an axis across the line of sight and by `spin` about its own normal; corners in order.
struct Plate {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;  // columns: the plate's x, y and normal
  double side;

  [[nodiscard]] Eigen::Vector3d local(double x, double y) const {
    return centre + axes * Eigen::Vector3d(x * side / 2, y * side / 2, 0);
  }
  [[nodiscard]] std::array<Eigen::Vector2d, 4> corners(const image::CameraIntrinsics& k) const {
    static constexpr double kC[4][2] = {{1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
    std::array<Eigen::Vector2d, 4> out;
    for (std::size_t i = 0; i < 4; ++i) out[i] = *k.project(local(kC[i][0], kC[i][1]));
    return out;
  }
  // The box of its projected outline, densely sampled (what a detector's box of it is).
  [[nodiscard]] std::array<double, 4> box(const image::CameraIntrinsics& k) const {
    std::array<double, 4> b{
        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (int i = 0; i <= 400; ++i) {
      const double s = -1 + 2.0 * (i % 101) / 100.0;
      const int edge = i / 101;
      const double x = edge < 2 ? (edge == 0 ? -1 : 1) : s;
      const double y = edge < 2 ? s : (edge == 2 ? -1 : 1);
      const Eigen::Vector2d p = *k.project(local(x, y));
      b = {std::min(b[0], p.x()), std::min(b[1], p.y()), std::max(b[2], p.x()),
           std::max(b[3], p.y())};
    }
    return b;
  }
};

// A plate at `range` along the ray through pixel (u, v), facing the camera (its normal along
// the ray) and then tilted by tilt_deg about its x axis and spun by spin_deg about its normal.
Plate plate_at(const image::CameraIntrinsics& k, double u, double v, double range, double side,
               double tilt_deg = 0, double spin_deg = 0) {
  const Eigen::Vector3d ray = k.ray(u, v);
  const Eigen::Vector3d normal = -ray;
  Eigen::Vector3d x = Eigen::Vector3d::UnitX().cross(normal).cross(normal).normalized();
  if (x.x() < 0) x = -x;
  const Eigen::Vector3d y = normal.cross(x);
  Eigen::Matrix3d axes;
  axes << x, y, normal;
  const double d = M_PI / 180;
  axes = axes * Eigen::AngleAxisd(spin_deg * d, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
         Eigen::AngleAxisd(tilt_deg * d, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return {ray * range, axes, side};
}

TEST(SizeRanger, ExactCornersGiveTheExactRangeAnywhereInTheLensAtAnyTilt) {
  const SizeRanger r(kWide);
  int cases = 0;
  for (const double range : {0.5, 1.0, 2.0, 3.5, 6.0}) {
    for (const auto& [u, v] :
         {std::pair{320.0, 180.0}, {80.0, 60.0}, {590.0, 320.0}, {40.0, 300.0}}) {
      for (const double tilt : {0.0, 35.0, 60.0}) {
        const Plate p = plate_at(kWide, u, v, range, 0.30, tilt, 20);
        const auto got = r.from_square(p.corners(kWide), 0.30);
        ASSERT_TRUE(got) << range << " m at " << u << "," << v << " tilt " << tilt;
        EXPECT_NEAR(got->range_m, range, 1e-6 * range) << u << "," << v << " tilt " << tilt;
        EXPECT_TRUE(got->from_corners);
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 60);
}

TEST(SizeRanger, CornersGivenTheOtherWayRoundOrFromAnotherCornerGiveTheSameRange) {
  const SizeRanger r(kWide);
  const Plate p = plate_at(kWide, 500, 100, 2.5, 0.30, 40, 10);
  auto c = p.corners(kWide);
  const double ahead = r.from_square(c, 0.30)->range_m;
  std::reverse(c.begin(), c.end());
  EXPECT_NEAR(r.from_square(c, 0.30)->range_m, ahead, 1e-9);
  std::rotate(c.begin(), c.begin() + 1, c.end());
  EXPECT_NEAR(r.from_square(c, 0.30)->range_m, ahead, 1e-9);
  EXPECT_NEAR(ahead, 2.5, 1e-6);
}

TEST(SizeRanger, WithoutUndoingTheLensACornerPlateIsWellOff) {
  const Plate p = plate_at(kWide, 60, 50, 3.0, 0.30);
  image::CameraIntrinsics pinhole = kWide;
  pinhole.distortion = {};
  const double naive = SizeRanger(pinhole).from_square(p.corners(kWide), 0.30)->range_m;
  // The barrel squeezes the picture's corners: the plate looks smaller, so farther.
  EXPECT_GT(naive, 3.0 * 1.05);
}

TEST(SizeRanger, AFacingPlatesBoxGivesItsRangeWithinAPercentOnTheAxisAndSevenOffIt) {
  const SizeRanger r(kWide);
  for (const double range : {0.5, 1.0, 2.0, 4.0, 6.0}) {
    // Off the axis as far as a 0.30 m plate at 0.5 m still fits in the picture.
    for (const auto& [u, v] : {std::pair{320.0, 180.0}, {180.0, 110.0}, {470.0, 250.0}}) {
      const Plate p = plate_at(kWide, u, v, range, 0.30);
      const auto got = r.from_box(p.box(kWide), 0.30);
      ASSERT_TRUE(got) << range << " m at " << u << "," << v;
      EXPECT_FALSE(got->from_corners);
      const double err = std::abs(got->range_m - range);
      if (u == 320.0) {
        EXPECT_LT(err, 0.01 * range) << range;
        // At 6 m the plate is a dozen pixels wide: a pixel is several percent, and the sigma
        // says so.
        EXPECT_GT(got->sigma_m, err) << range;
      } else {
        // A plate off the axis facing the camera is not parallel to the picture: its outline
        // is a trapezoid whose far corners stretch the box (nearer is worse: the plate spans
        // more of the lens). The box says so little; the corners say it exactly.
        EXPECT_LT(err, 0.07 * range) << range << " m at " << u << "," << v;
        EXPECT_LT(got->range_m, range);
      }
    }
  }
}

TEST(SizeRanger, ABoxTakesItsLargerUnclippedSideAndNothingWhenTheFrameClipsBoth) {
  const SizeRanger r(kWide);
  // A plate tilted back 60 deg about its x axis: its box is half as tall as it is wide.
  const Plate p = plate_at(kWide, 320, 180, 2.0, 0.30, 60);
  const auto b = p.box(kWide);
  ASSERT_LT(b[3] - b[1], 0.6 * (b[2] - b[0]));
  // The width is used; it comes out 6.5 % near, as the plate's near edge is 0.13 m nearer and
  // so wider in the picture than its middle (the corners have no such bias).
  EXPECT_NEAR(r.from_box(b, 0.30)->range_m, 2.0 * (1 - 0.065), 0.01);
  // Clipped on the left: the width is not the plate's; the height alone is used (and, being the
  // foreshortened side, says the plate is farther than it is).
  const auto clipped_x = r.from_box({0, b[1], b[2], b[3]}, 0.30);
  ASSERT_TRUE(clipped_x);
  EXPECT_GT(clipped_x->range_m, 3.0);
  EXPECT_FALSE(r.from_box({0, 0, b[2], b[3]}, 0.30));
  EXPECT_FALSE(r.from_box({100, 359, 200, 100}, 0.30));  // upside-down box, clipped below
  EXPECT_FALSE(r.from_box(b, 0));
  EXPECT_FALSE(r.from_box(b, -0.3));
}

TEST(SizeRanger, NoisyCornersAreWithinTheStatedSigma) {
  SizeRanger::Config config;
  config.corner_sigma_px = 0.5;
  config.size_tolerance = 0;
  const SizeRanger r(kWide, config);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 0.5);
  std::uniform_real_distribution<double> u(60, 580), v(50, 310), range(0.5, 6), tilt(0, 55);
  int within_3 = 0, n = 0;
  double sum_z2 = 0;
  for (int i = 0; i < 2000; ++i) {
    const double truth = range(rng);
    const Plate p = plate_at(kWide, u(rng), v(rng), truth, 0.30, tilt(rng), 30);
    auto c = p.corners(kWide);
    for (auto& q : c) q += Eigen::Vector2d(noise(rng), noise(rng));
    const auto got = r.from_square(c, 0.30);
    if (!got) continue;  // a far plate's corners under 4 px apart
    const double z = (got->range_m - truth) / got->sigma_m;
    sum_z2 += z * z;
    within_3 += std::abs(z) <= 3 ? 1 : 0;
    ++n;
  }
  ASSERT_GT(n, 1900);
  const double rms_z = std::sqrt(sum_z2 / n);
  // The sigma is the error's own size: neither far too small nor far too large.
  EXPECT_GT(rms_z, 0.8);
  EXPECT_LT(rms_z, 1.25);
  // Not quite normal: a far plate's corners are 15 px apart, where half a pixel is no longer
  // small and the error's tails are longer than the linearised sigma says.
  EXPECT_GT(within_3, 0.97 * n);
}

TEST(SizeRanger, TheSigmaGrowsWithTheSquareOfTheRangeAndHoldsTheSizeTolerance) {
  SizeRanger::Config config;
  config.size_tolerance = 0.02;
  const SizeRanger r(kWide, config);
  const auto near = r.from_square(plate_at(kWide, 320, 180, 1.0, 0.30).corners(kWide), 0.30);
  const auto far = r.from_square(plate_at(kWide, 320, 180, 4.0, 0.30).corners(kWide), 0.30);
  ASSERT_TRUE(near && far);
  // About the square (less: the near plate spans a wider angle, where the tangent grows).
  EXPECT_GT(far->pixels_m / near->pixels_m, 12.5);
  EXPECT_LT(far->pixels_m / near->pixels_m, 16.5);
  EXPECT_NEAR(near->size_m, 0.02, 1e-9);
  EXPECT_NEAR(far->size_m, 0.08, 1e-6);
  EXPECT_NEAR(far->sigma_m, std::hypot(far->pixels_m, far->size_m), 1e-12);
}

TEST(SizeRanger, CornersThatAreNotAPlateGiveNothing) {
  const SizeRanger r(kWide);
  auto c = plate_at(kWide, 320, 180, 2.0, 0.30).corners(kWide);
  std::swap(c[1], c[2]);  // a bow tie
  EXPECT_FALSE(r.from_square(c, 0.30));
  const std::array<Eigen::Vector2d, 4> tiny{
      Eigen::Vector2d{300, 180}, {302, 180}, {302, 182}, {300, 182}};
  EXPECT_FALSE(r.from_square(tiny, 0.30));
}

TEST(SizeRanger, ABadConfigurationNamesTheField) {
  SizeRanger::Config c;
  c.size_tolerance = -0.1;
  try {
    SizeRanger r(kWide, c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("size_tolerance"), std::string::npos);
  }
  EXPECT_THROW(SizeRanger(image::CameraIntrinsics{}), std::invalid_argument);
}

}  // namespace
}  // namespace scorpion::vehicle::measure
