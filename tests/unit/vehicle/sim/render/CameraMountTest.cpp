#include "vehicle/sim/render/CameraMount.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "vehicle/image/LensPresets.hpp"

#include "tests/unit/vehicle/sim/render/RenderTestScenes.hpp"

namespace scorpion::vehicle::sim::render {
namespace {
using testing::pose;

TEST(CameraMount, FrontLooksForwardAndThirtyDegreesDown) {
  const CameraMount m = CameraMount::front();
  const auto p = m.camera_pose(pose(1, 2, 3));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR((p->position_ned - Eigen::Vector3d(1.25, 2, 2.95)).norm(), 0, 1e-12);
  const Eigen::Vector3d axis = p->r_world_cam * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((axis - Eigen::Vector3d(std::cos(M_PI / 6), 0, std::sin(M_PI / 6))).norm(), 0, 1e-12);
  // Image right is the vehicle's right (east when heading north), image down is below.
  EXPECT_NEAR((p->r_world_cam * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0,
              1e-12);
  EXPECT_GT((p->r_world_cam * Eigen::Vector3d::UnitY()).z(), 0.8);
}

TEST(CameraMount, FollowsTheVehiclesHeading) {
  const CameraMount m = CameraMount::wide();
  const auto p = m.camera_pose(pose(0, 0, 2, 0, 0, 90));  // heading east
  ASSERT_TRUE(p.has_value());
  const Eigen::Vector3d axis = p->r_world_cam * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(axis.x(), 0, 1e-12);
  EXPECT_NEAR(axis.y(), std::cos(M_PI / 4), 1e-12);
  EXPECT_NEAR(axis.z(), std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR((p->position_ned - Eigen::Vector3d(0, 0.28, 2.1)).norm(), 0, 1e-12);
}

TEST(CameraMount, PublishedFieldsOfView) {
  const auto front = front_camera_intrinsics();
  const auto wide = wide_camera_intrinsics(1280, 720);
  // Square pixels, the horizontal field through the lens as specified, the vertical one what
  // the lens and the 16:9 sensor give (a little under a pinhole's, the barrel squeezes it).
  EXPECT_DOUBLE_EQ(front.fx, front.fy);
  EXPECT_DOUBLE_EQ(wide.fx, wide.fy);
  EXPECT_NEAR(front.hfov_deg(), 66, 1e-6);
  EXPECT_NEAR(wide.hfov_deg(), 102, 1e-6);
  EXPECT_NEAR(front.vfov_deg(), 39.6, 0.1);
  EXPECT_NEAR(wide.vfov_deg(), 63.3, 0.1);
  EXPECT_EQ(front.distortion, image::LensPresets::pi_camera3_flat_port());
  EXPECT_EQ(wide.distortion, image::LensPresets::pi_camera3_wide_flat_port());
}

TEST(CameraMount, RefusesBrokenPoses) {
  sim::TruthPose p = pose(0, 0, 1);
  p.attitude_wxyz = {0.5, 0, 0, 0};
  EXPECT_FALSE(CameraMount::front().camera_pose(p).has_value());
  p = pose(0, 0, 1);
  p.position_ned[2] = std::nan("");
  EXPECT_FALSE(CameraMount::front().camera_pose(p).has_value());
}

}  // namespace
}  // namespace scorpion::vehicle::sim::render
