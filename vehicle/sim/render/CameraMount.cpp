#include "vehicle/sim/render/CameraMount.hpp"

#include <cmath>
#include <numbers>

#include "vehicle/image/LensPresets.hpp"

namespace scorpion::vehicle::sim::render {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Eigen::Matrix3d CameraMount::r_body_cam() const {
  // Untilted: camera z (forward) = body x, camera x (right) = body y, camera y (down) = body z.
  Eigen::Matrix3d level;
  level.col(0) = Eigen::Vector3d::UnitY();
  level.col(1) = Eigen::Vector3d::UnitZ();
  level.col(2) = Eigen::Vector3d::UnitX();
  // Tilting down is a negative pitch (FRD: positive pitch raises the nose).
  return Eigen::AngleAxisd(-tilt_down_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() * level;
}

std::optional<CameraPose> CameraMount::camera_pose(const sim::TruthPose& vehicle) const {
  const auto& q = vehicle.attitude_wxyz;
  const auto& p = vehicle.position_ned;
  for (const double v : {q[0], q[1], q[2], q[3], p[0], p[1], p[2]}) {
    if (!std::isfinite(v)) return std::nullopt;
  }
  const Eigen::Quaterniond att(q[0], q[1], q[2], q[3]);
  if (std::abs(att.norm() - 1.0) > 0.05) return std::nullopt;
  const Eigen::Matrix3d r_world_body = att.normalized().toRotationMatrix();
  CameraPose pose;
  pose.position_ned = Eigen::Vector3d(p[0], p[1], p[2]) + r_world_body * offset_body_m;
  pose.r_world_cam = r_world_body * r_body_cam();
  return pose;
}

sim::TruthPose CameraMount::vehicle_pose(const CameraPose& camera) const {
  const Eigen::Matrix3d r_world_body = camera.r_world_cam * r_body_cam().transpose();
  const Eigen::Vector3d body = camera.position_ned - r_world_body * offset_body_m;
  const Eigen::Quaterniond q(r_world_body);
  sim::TruthPose pose;
  pose.position_ned = {body.x(), body.y(), body.z()};
  pose.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
  return pose;
}

CameraMount CameraMount::front() {
  return {"front", Eigen::Vector3d(0.25, 0.0, -0.05), 30 * kDeg};
}

CameraMount CameraMount::wide() {
  return {"wide", Eigen::Vector3d(0.28, 0.0, 0.10), 45 * kDeg};
}

CameraMount CameraMount::down() {
  return {"down", Eigen::Vector3d(0.0, 0.0, 0.12), 90 * kDeg};
}

image::CameraIntrinsics front_camera_intrinsics(int width, int height) {
  return image::CameraIntrinsics::from_fov(width, height, 66,
                                           image::LensPresets::pi_camera3_flat_port());
}

image::CameraIntrinsics wide_camera_intrinsics(int width, int height) {
  return image::CameraIntrinsics::from_fov(width, height, 102,
                                           image::LensPresets::pi_camera3_wide_flat_port());
}

image::CameraIntrinsics down_camera_intrinsics(int width, int height) {
  return image::CameraIntrinsics::from_fov(width, height, 66,
                                           image::LensPresets::pi_camera3_flat_port());
}

}  // namespace scorpion::vehicle::sim::render
