#include "vehicle/sim/camera/SeabedOdometer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::sim::camera {

void SeabedOdometerConfig::validate() const {
  auto check = [](bool ok, const char* field, double v, const char* allowed) {
    if (!ok) {
      throw std::invalid_argument(std::string("seabed odometer: ") + field + " = " +
                                  std::to_string(v) + " is not allowed (" + allowed + ")");
    }
  };
  check(rate_hz >= 1 && rate_hz <= 60, "rate_hz", rate_hz, "1 to 60 Hz");
  check(latency_s >= 0 && latency_s < 1 / rate_hz, "latency_s", latency_s,
        "0 s to one frame period");
  check(width >= 32 && width <= 1920, "width", width, "32 to 1920 px");
  check(height >= 16 && height <= 1080, "height", height, "16 to 1080 px");
  odometry.validate();
}

namespace {

const SeabedOdometerConfig& validated(const SeabedOdometerConfig& c) {
  c.validate();
  return c;
}

}  // namespace

SeabedOdometer::SeabedOdometer(std::shared_ptr<const render::PreparedScene> scene,
                               const SeabedOdometerConfig& config)
    : cfg_(validated(config)),
      scene_(std::move(scene)),
      camera_(render::SyntheticCamera::down(scene_, cfg_.width, cfg_.height)),
      odometry_(camera_->intrinsics(), camera_->mount().r_body_cam(),
                camera_->mount().offset_body_m, cfg_.odometry),
      period_ns_(std::llround(1e9 / cfg_.rate_hz)),
      latency_ns_(std::llround(cfg_.latency_s * 1e9)) {}

void SeabedOdometer::set_scene(std::shared_ptr<const render::PreparedScene> scene) {
  scene_ = std::move(scene);
  camera_ = render::SyntheticCamera::down(scene_, cfg_.width, cfg_.height);
}

void SeabedOdometer::sample(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out) {
  if (!started_) {
    started_ = true;
    next_ns_ = t_ns;
  }
  if (pending_ && t_ns >= pending_t_ns_ + latency_ns_) {
    pending_ = false;
    have_reported_ = true;
    reported_t_ns_ = pending_t_ns_;
    reported_ = pending_result_;
  }
  if (t_ns >= next_ns_) {
    next_ns_ += period_ns_;
    if (next_ns_ <= t_ns) next_ns_ = t_ns + period_ns_;
    sim::TruthPose pose;
    pose.t_mono_ns = t_ns;
    for (int i = 0; i < 3; ++i) {
      pose.position_ned[static_cast<std::size_t>(i)] = truth.position_ned[i];
    }
    const auto& q = truth.attitude;
    pose.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
    camera_->render(pose, static_cast<double>(t_ns) * 1e-9, frame_, objects_);
    // What the vehicle knows: its attitude sensor, and the seabed's charted depth below its
    // depth sensor (an altimeter would give the same on a flat bottom).
    const Eigen::Quaterniond measured(out.attitude_wxyz[0], out.attitude_wxyz[1],
                                      out.attitude_wxyz[2], out.attitude_wxyz[3]);
    const double altitude = scene_->scene().seabed_depth_m - out.depth_m;
    pending_result_ = odometry_.add_frame(frame_, measured, altitude);
    pending_t_ns_ = t_ns;
    pending_ = true;
    ++frames_;
    if (pending_result_.trusted()) ++trusted_frames_;
    if (latency_ns_ == 0) {
      pending_ = false;
      have_reported_ = true;
      reported_t_ns_ = t_ns;
      reported_ = pending_result_;
    }
  }
  out.visual_valid = have_reported_ && reported_.trusted();
  out.visual_low_texture = have_reported_ && reported_.verdict == nav::VisualVerdict::kLowTexture;
  out.visual_t_mono_ns = have_reported_ ? reported_t_ns_ : 0;
  out.visual_position_ne = {reported_.position_ne.x(), reported_.position_ne.y()};
}

}  // namespace scorpion::vehicle::sim::camera
