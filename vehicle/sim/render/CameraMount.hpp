#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/sim/TruthPose.hpp"

namespace scorpion::vehicle::sim::render {

// Where a camera is in the world for one frame: its optical centre and the rotation from the
// camera frame (x right, y down, z forward) to world NED.
struct CameraPose {
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
  Eigen::Matrix3d r_world_cam = Eigen::Matrix3d::Identity();
  [[nodiscard]] Eigen::Vector3d to_camera(const Eigen::Vector3d& p_ned) const {
    return r_world_cam.transpose() * (p_ned - position_ned);
  }
};

// How a camera sits on the hull: its optical centre in body FRD from the centre of origin and
// the tilt of its optical axis below the body x axis (no roll, no pan).
struct CameraMount {
  std::string name;
  Eigen::Vector3d offset_body_m = Eigen::Vector3d::Zero();
  double tilt_down_rad = 0;

  // Camera frame -> body FRD.
  [[nodiscard]] Eigen::Matrix3d r_body_cam() const;
  // The camera's pose for a vehicle pose; nothing when the pose is not finite or its
  // quaternion is not close to unit length (a corrupt sample must not render garbage).
  [[nodiscard]] std::optional<CameraPose> camera_pose(const sim::TruthPose& vehicle) const;
  // The vehicle pose that puts this camera at `camera` (the inverse of camera_pose): for
  // views set up from the camera's side (calibration sets, measurement tests).
  [[nodiscard]] sim::TruthPose vehicle_pose(const CameraPose& camera) const;

  // The main camera (Pi Camera 3, 66 deg across, about 40 deg high): in the front of the
  // electronics tube, 0.25 m ahead of and 0.05 m above the centre of origin, tilted 30 deg down so
  // that from 2.5 m above the seabed the view spans the bottom from about 2.3 m to 15 m ahead, the
  // centre of the image 4.7 m ahead: the pilot sees where the vehicle is going and the ground.
  static CameraMount front();
  // The wide camera (Pi Camera 3 Wide, 102 deg across, about 63 deg high): low on the bow, 0.28 m
  // ahead and 0.10 m below the centre of origin, tilted 45 deg down to look over the manipulators'
  // workspace: from 2.4 m up it sees the bottom from 0.8 m ahead (under the grippers) outwards.
  static CameraMount wide();
  // The down-looking camera (a Pi Camera 3, 66 deg across) under the hull for visual station
  // keeping: 0.12 m below the centre of origin, on the axis, optical axis straight down, the top
  // of the image towards the bow. From 2 m up it sees 2.6 m by 1.5 m of seabed.
  static CameraMount down();
};

// The true intrinsics of the two cameras at a resolution: square pixels, the horizontal field
// of view through the lens fixed (66 and 102 deg), the lenses of image::LensPresets.
image::CameraIntrinsics front_camera_intrinsics(int width = 640, int height = 360);
image::CameraIntrinsics wide_camera_intrinsics(int width = 640, int height = 360);
image::CameraIntrinsics down_camera_intrinsics(int width = 160, int height = 90);

}  // namespace scorpion::vehicle::sim::render
