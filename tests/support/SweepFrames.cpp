#include "tests/support/SweepFrames.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "vehicle/sim/render/PreparedScene.hpp"
#include "vehicle/sim/render/Scene.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

namespace scorpion::tests {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

SweepFrames::SweepFrames(const Options& options) {
  namespace render = vehicle::sim::render;
  const auto scene = std::make_shared<const render::PreparedScene>(render::Scene::default_scene());
  auto cam = render::SyntheticCamera::front(scene, options.width, options.height);
  camera_ = cam->intrinsics();
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> yaw_noise(0, options.yaw_noise_deg * kDeg);
  std::normal_distribution<double> tilt_noise(0, options.tilt_noise_deg * kDeg);
  const double depth = scene->scene().seabed_depth_m - options.altitude_m;
  for (int i = 0; i < options.frames; ++i) {
    const double yaw = 2 * std::numbers::pi * i / options.frames;
    vehicle::sim::TruthPose pose;
    pose.position_ned = {0, 0, depth};
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    pose.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
    cv::Mat bgr;
    std::vector<vehicle::sim::camera::GroundTruthObject> objects;
    cam->render(pose, 0.0, bgr, objects);
    const Eigen::Matrix3d truth = cam->mount().camera_pose(pose)->r_world_cam;
    const Eigen::Matrix3d error = (Eigen::AngleAxisd(yaw_noise(rng), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(tilt_noise(rng), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(tilt_noise(rng), Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
    truth_.push_back(truth);
    frames_.push_back({bgr.clone(), error * truth});
  }
}

double SweepFrames::heading_deg(std::size_t i) const {
  const Eigen::Vector3d axis = truth_[i].col(2);
  return std::atan2(axis.y(), axis.x()) / kDeg;
}

}  // namespace scorpion::tests
