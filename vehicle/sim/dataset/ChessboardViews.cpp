#include "vehicle/sim/dataset/ChessboardViews.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "vehicle/sim/render/CameraMount.hpp"
#include "vehicle/sim/render/SplitMix.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

namespace scorpion::vehicle::sim::dataset {
namespace {
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kSeabedM = 5.0;
constexpr int kBorderPx = 6;  // every corner at least this far inside the image
}  // namespace

ChessboardViews::ChessboardViews(const std::string& camera, int width, int height,
                                 render::Chessboard board)
    : camera_(camera), board_(std::move(board)) {
  if (camera == "front") {
    k_ = render::front_camera_intrinsics(width, height);
  } else if (camera == "wide") {
    k_ = render::wide_camera_intrinsics(width, height);
  } else {
    throw std::invalid_argument("camera '" + camera + "' must be front or wide");
  }
  render::Scene s;
  s.seabed_depth_m = kSeabedM;
  s.water.turbidity = 0.3;  // calibrate in clear water, as one would
  board_.id = 1;
  board_.centre_ne = Eigen::Vector2d::Zero();
  board_.yaw_rad = 0;
  s.objects.emplace_back(board_);
  scene_ = std::make_shared<const render::PreparedScene>(std::move(s));
}

std::vector<ChessboardView> ChessboardViews::render(int count, std::uint64_t seed) const {
  const render::CameraMount mount =
      camera_ == "wide" ? render::CameraMount::wide() : render::CameraMount::front();
  render::SyntheticCamera cam(scene_, k_, mount);
  render::SplitMix rng(seed * 7919 + 17);
  const double sx = board_.squares_x * board_.square_m, sy = board_.squares_y * board_.square_m;
  // The inner corners in the world (NED) and the whole printed board's corners.
  std::vector<Eigen::Vector3d> inner, outline;
  const double z = kSeabedM - 0.002;
  for (int r = 1; r < board_.squares_y; ++r) {
    for (int c = 1; c < board_.squares_x; ++c) {
      inner.emplace_back(-sx / 2 + c * board_.square_m, -sy / 2 + r * board_.square_m, z);
    }
  }
  for (const double fx : {-1.0, 1.0}) {
    for (const double fy : {-1.0, 1.0}) {
      outline.emplace_back(fx * board_.length_m() / 2, fy * board_.width_m() / 2, z);
    }
  }
  // A distance at which the board spans about half the image's width.
  const double d_half = k_.fx * sx / (0.5 * k_.width);
  std::vector<ChessboardView> out;
  std::vector<camera::GroundTruthObject> objects;
  // The board's centre is sent in turn to each of nine places in the picture (the corners, the
  // edges' middles, the centre): views that only fill the middle leave the lens's edges, where
  // it distorts most, unconstrained.
  const double places[3] = {0.2, 0.5, 0.8};
  for (int attempts = 0; static_cast<int>(out.size()) < count && attempts < count * 20000;
       ++attempts) {
    const auto cell = out.size() % 9;
    const double want_u = places[cell % 3] * k_.width, want_v = places[cell / 3] * k_.height;
    const double tilt = rng.uniform(0, 45) * kDeg, azimuth = rng.uniform(0, 360) * kDeg;
    const double dist = d_half * rng.uniform(0.9, 1.8);
    const Eigen::Vector3d from_board(std::sin(tilt) * std::cos(azimuth),
                                     std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
    const Eigen::Vector3d cam_pos = Eigen::Vector3d(0, 0, z) + dist * from_board;
    // Aim past the board's centre so that it lands anywhere in the picture.
    const Eigen::Vector3d aim(rng.uniform(-1.6, 1.6) * sx, rng.uniform(-1.6, 1.6) * sy, z);
    const Eigen::Vector3d fwd = (aim - cam_pos).normalized();
    Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ());
    if (right.norm() < 1e-6) right = Eigen::Vector3d::UnitY();
    right.normalize();
    const double roll = rng.uniform(-180, 180) * kDeg;
    right = Eigen::AngleAxisd(roll, fwd) * right;
    Eigen::Matrix3d r_world_cam;
    r_world_cam.col(0) = right;
    r_world_cam.col(1) = fwd.cross(right);
    r_world_cam.col(2) = fwd;
    // The vehicle's pose that puts its camera there.
    render::CameraPose wanted;
    wanted.position_ned = cam_pos;
    wanted.r_world_cam = r_world_cam;
    const sim::TruthPose pose = mount.vehicle_pose(wanted);
    const auto cam_pose = mount.camera_pose(pose);
    if (!cam_pose) continue;
    bool inside = true;
    for (const auto& p : outline) {
      const auto px = k_.project(cam_pose->to_camera(p));
      inside = inside && px && px->x() >= kBorderPx && px->y() >= kBorderPx &&
               px->x() <= k_.width - 1 - kBorderPx && px->y() <= k_.height - 1 - kBorderPx;
    }
    if (!inside) continue;
    const auto centre = k_.project(cam_pose->to_camera(Eigen::Vector3d(0, 0, z)));
    if (!centre || std::abs(centre->x() - want_u) > 0.12 * k_.width ||
        std::abs(centre->y() - want_v) > 0.12 * k_.height) {
      continue;
    }
    ChessboardView v;
    v.pose = pose;
    for (const auto& p : inner) {
      const auto px = *k_.project(cam_pose->to_camera(p));
      v.corners_px.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()));
    }
    cam.render(pose, 0.0, v.bgr, objects);
    out.push_back(std::move(v));
  }
  if (static_cast<int>(out.size()) < count) {
    throw std::runtime_error("could not place " + std::to_string(count) +
                             " chessboard views in the image (the board is too big for it)");
  }
  return out;
}

}  // namespace scorpion::vehicle::sim::dataset
