#include "vehicle/image/CameraIntrinsics.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "vehicle/image/LensPresets.hpp"

namespace scorpion::vehicle::image {
namespace {

TEST(CameraIntrinsics, PinholeFieldOfViewRoundTripsWithSquarePixels) {
  const auto k = CameraIntrinsics::from_fov(640, 360, 66);
  EXPECT_NEAR(k.hfov_deg(), 66, 1e-9);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_NEAR(k.fx, 320 / std::tan(33 * M_PI / 180), 1e-9);
  // Square pixels: the vertical field follows from the height.
  EXPECT_NEAR(k.vfov_deg(), 2 * std::atan(180 / k.fx) * 180 / M_PI, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 320);
  EXPECT_DOUBLE_EQ(k.cy, 180);
  const auto big = k.scaled_to(1280, 720);
  EXPECT_NEAR(big.fx, 2 * k.fx, 1e-9);
  EXPECT_NEAR(big.fy, 2 * k.fy, 1e-9);
}

TEST(CameraIntrinsics, TheFieldOfViewIsThroughTheLens) {
  const auto lens = LensPresets::pi_camera3_wide_flat_port();
  const auto k = CameraIntrinsics::from_fov(640, 360, 102, lens);
  EXPECT_TRUE(k.distorted());
  EXPECT_NEAR(k.hfov_deg(), 102, 1e-6);
  // A barrel lens squeezes the edges in, so the same 102 deg need a longer focal length than
  // a pinhole's.
  const auto pinhole = CameraIntrinsics::from_fov(640, 360, 102);
  EXPECT_GT(k.fx, pinhole.fx * 1.1);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_EQ(k.scaled_to(1280, 720).distortion, lens);
  EXPECT_NEAR(k.scaled_to(1280, 720).hfov_deg(), 102, 1e-6);
}

TEST(CameraIntrinsics, ProjectAndRayAgreeThroughTheLens) {
  for (const auto& lens : {std::array<double, 5>{}, LensPresets::pi_camera3_wide_flat_port()}) {
    const auto k = CameraIntrinsics::from_fov(640, 360, 102, lens);
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(0.3, -0.2, 2.0), Eigen::Vector3d(-1.9, 1.0, 2.0),
          Eigen::Vector3d(2.2, 1.2, 2.0)}) {
      const auto px = k.project(p);
      ASSERT_TRUE(px.has_value());
      const Eigen::Vector3d r = k.ray(px->x(), px->y());
      EXPECT_NEAR((r - p.normalized()).norm(), 0, 1e-10);
    }
    EXPECT_FALSE(k.project(Eigen::Vector3d(0, 0, -1)).has_value());
    // The edges of the image are the field of view apart (half of it each side, to within
    // what the decentring terms shift).
    const Eigen::Vector3d left = k.ray(0, k.cy), right = k.ray(k.width, k.cy);
    EXPECT_NEAR((std::atan2(-left.x(), left.z()) + std::atan2(right.x(), right.z())) * 180 / M_PI,
                102, 1e-6);
    EXPECT_NEAR(std::atan2(-left.x(), left.z()) * 180 / M_PI, 51, 0.1);
  }
}

TEST(CameraIntrinsics, DistortionIsOpenCvs) {
  const auto k =
      CameraIntrinsics::from_fov(640, 360, 102, LensPresets::pi_camera3_wide_flat_port());
  const cv::Matx33d cam(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> dist(k.distortion.begin(), k.distortion.end());
  std::vector<cv::Point3d> points{{0.3, -0.2, 2.0}, {-1.5, 0.9, 2.0}, {1.8, 1.1, 2.5}};
  std::vector<cv::Point2d> theirs;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cam, dist, theirs);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto ours = k.project({points[i].x, points[i].y, points[i].z});
    ASSERT_TRUE(ours.has_value());
    EXPECT_NEAR(ours->x(), theirs[i].x, 1e-9);
    EXPECT_NEAR(ours->y(), theirs[i].y, 1e-9);
    // And undistort_pixel lands where the pinhole would have put the point.
    const Eigen::Vector2d ideal = k.undistort_pixel(ours->x(), ours->y());
    EXPECT_NEAR(ideal.x(), k.fx * points[i].x / points[i].z + k.cx, 1e-8);
    EXPECT_NEAR(ideal.y(), k.fy * points[i].y / points[i].z + k.cy, 1e-8);
  }
}

TEST(CameraIntrinsics, APointBeyondTheLensModelLandsOutsideTheImage) {
  const auto k = CameraIntrinsics::from_fov(640, 360, 60, {-0.3, 0, 0, 0, 0});
  // At 80 deg off axis the polynomial has folded back towards the centre; the point must not
  // be drawn inside the picture.
  const auto px = k.project({std::tan(80 * M_PI / 180), 0, 1});
  ASSERT_TRUE(px.has_value());
  EXPECT_GT(px->x(), k.width);
}

TEST(CameraIntrinsics, RejectsNonsense) {
  EXPECT_THROW(CameraIntrinsics::from_fov(0, 360, 66), std::invalid_argument);
  EXPECT_THROW(CameraIntrinsics::from_fov(640, 360, 180), std::invalid_argument);
  EXPECT_THROW(CameraIntrinsics::from_fov(640, 360, 66, {NAN, 0, 0, 0, 0}), std::invalid_argument);
  // A lens that folds back inside the field of view is not a lens.
  EXPECT_THROW(CameraIntrinsics::from_fov(640, 360, 120, {-0.5, 0, 0, 0, 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace scorpion::vehicle::image
