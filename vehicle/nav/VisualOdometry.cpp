#include "vehicle/nav/VisualOdometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::nav {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180;

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d fwd = q * Eigen::Vector3d::UnitX();
  return std::atan2(fwd.y(), fwd.x());
}

double wrap_pi(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

cv::Mat to_cv(const Eigen::Matrix3d& m) {
  cv::Mat out(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.at<double>(r, c) = m(r, c);
  }
  return out;
}

}  // namespace

std::string_view to_string(VisualVerdict v) {
  switch (v) {
    case VisualVerdict::kTracking:
      return "tracking";
    case VisualVerdict::kFirstFrame:
      return "first_frame";
    case VisualVerdict::kLowTexture:
      return "low_texture";
    case VisualVerdict::kLowQuality:
      return "low_quality";
    case VisualVerdict::kBadInput:
      return "bad_input";
  }
  return "bad_input";
}

void VisualOdometryConfig::validate() const {
  auto check = [](bool ok, const char* field, double v, const char* allowed) {
    if (!ok) {
      throw std::invalid_argument(std::string("visual odometry: ") + field + " = " +
                                  std::to_string(v) + " is not allowed (" + allowed + ")");
    }
  };
  check(work_width >= 32 && work_width <= 1920, "work_width", work_width, "32 to 1920 px");
  check(min_texture >= 0 && min_texture < 1, "min_texture", min_texture, "0 to 1");
  check(smoothing_px >= 0.3 && smoothing_px <= 5, "smoothing_px", smoothing_px, "0.3 to 5 px");
  check(min_response >= 0 && min_response < 1, "min_response", min_response, "0 to 1");
  check(keyframe_shift_fraction > 0 && keyframe_shift_fraction <= 0.4, "keyframe_shift_fraction",
        keyframe_shift_fraction, "0 to 0.4 of the frame");
  check(keyframe_yaw_deg > 0 && keyframe_yaw_deg <= 30, "keyframe_yaw_deg", keyframe_yaw_deg,
        "0 to 30 deg");
  check(min_altitude_m > 0 && min_altitude_m < max_altitude_m, "min_altitude_m", min_altitude_m,
        "> 0 and below max_altitude_m");
  check(max_altitude_m <= 1000, "max_altitude_m", max_altitude_m, "up to 1000 m");
}

VisualOdometry::VisualOdometry(const image::CameraIntrinsics& k, const Eigen::Matrix3d& r_body_cam,
                               const Eigen::Vector3d& offset_body_m,
                               const VisualOdometryConfig& cfg)
    : cfg_(cfg), r_body_cam_(r_body_cam), offset_body_m_(offset_body_m) {
  cfg_.validate();
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0)) {
    throw std::invalid_argument("visual odometry: the camera intrinsics are empty (width " +
                                std::to_string(k.width) + ", fx " + std::to_string(k.fx) + ")");
  }
  // The level view keeps the camera's own axes, turned to the vertical: a camera that does not
  // look roughly down has no seabed under its principal point.
  if (r_body_cam.col(2).z() < std::cos(25 * kRadPerDeg)) {
    throw std::invalid_argument(
        "visual odometry: the camera's optical axis is more than 25 deg from body down; mount a "
        "down-looking camera");
  }
  const int w = std::min(cfg_.work_width, k.width);
  const int h = std::max(8, static_cast<int>(std::lround(static_cast<double>(k.height) * w /
                                                         static_cast<double>(k.width))));
  k_ = k.scaled_to(w, h);
  frame_width_ = k.width;
  frame_height_ = k.height;
  k_cv_ = (cv::Mat_<double>(3, 3) << k_.fx, 0, k_.cx, 0, k_.fy, k_.cy, 0, 0, 1);
  dist_cv_ = cv::Mat(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) dist_cv_.at<double>(0, i) = k_.distortion[static_cast<size_t>(i)];
  cv::createHanningWindow(window_, cv::Size(w, h), CV_32F);
  reset();
}

void VisualOdometry::reset() {
  have_keyframe_ = false;
  rekey_ = false;
  key_yaw_rad_ = 0;
  key_camera_ne_.setZero();
  key_altitude_m_ = 0;
  last_position_ne_.setZero();
}

Eigen::Matrix3d VisualOdometry::level_camera(double yaw_rad) const {
  // The camera as mounted on a level hull heading yaw_rad (camera frame -> NED).
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r_body_cam_;
}

void VisualOdometry::to_level_view(const Eigen::Matrix3d& r_world_cam, double yaw_rad,
                                   cv::Mat& out) {
  // initUndistortRectifyMap takes each output ray back to the source camera through R^T: the
  // output is the level camera V, so R^T = R_cam^T R_V.
  const Eigen::Matrix3d r = level_camera(yaw_rad).transpose() * r_world_cam;
  cv::initUndistortRectifyMap(k_cv_, dist_cv_, to_cv(r), k_cv_, grey_.size(), CV_32FC1, map_x_,
                              map_y_);
  const double fill = cv::mean(grey_)[0];
  cv::remap(grey_, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(fill));
}

void VisualOdometry::smooth(const cv::Mat& level, cv::Mat& out) const {
  // The finest detail of a small frame is aliased differently in every view and blurred
  // differently by every resampling; phase correlation weighs all frequencies alike, so it is
  // taken out first.
  cv::GaussianBlur(level, out, cv::Size(0, 0), cfg_.smoothing_px);
}

double VisualOdometry::texture_of(const cv::Mat& level) {
  // Contrast of what is left once the slow shading (vignette, light falloff) is taken out,
  // over the middle of the frame, where the level view has no filled borders.
  cv::GaussianBlur(level, blur_, cv::Size(0, 0), 2.0);
  cv::subtract(level, blur_, blur_);
  const int bx = level.cols / 8;
  const int by = level.rows / 8;
  const cv::Rect mid(bx, by, level.cols - 2 * bx, level.rows - 2 * by);
  cv::Scalar mean, sd;
  cv::meanStdDev(blur_(mid), mean, sd);
  const double brightness = cv::mean(level(mid))[0];
  return sd[0] / std::max(brightness, 1e-3);
}

void VisualOdometry::make_keyframe(const Eigen::Matrix3d& r_world_cam, double yaw_rad,
                                   const Eigen::Vector2d& camera_ne, double camera_altitude_m) {
  to_level_view(r_world_cam, yaw_rad, blur_);
  smooth(blur_, keyframe_);
  cv::multiply(keyframe_, window_, keyframe_);
  have_keyframe_ = true;
  rekey_ = false;
  key_yaw_rad_ = yaw_rad;
  key_camera_ne_ = camera_ne;
  key_altitude_m_ = camera_altitude_m;
}

VisualOdometryResult VisualOdometry::add_frame(const cv::Mat& frame,
                                               const Eigen::Quaterniond& attitude,
                                               double altitude_m) {
  VisualOdometryResult out;
  out.position_ne = last_position_ne_;
  const bool type_ok = frame.depth() == CV_8U && (frame.channels() == 1 || frame.channels() == 3);
  const double qn = attitude.coeffs().norm();
  if (frame.empty() || !type_ok || frame.cols != frame_width_ || frame.rows != frame_height_ ||
      !std::isfinite(qn) || std::abs(qn - 1) > 1e-3 || !std::isfinite(altitude_m)) {
    return out;
  }
  const Eigen::Matrix3d r_wb = attitude.normalized().toRotationMatrix();
  const Eigen::Matrix3d r_world_cam = r_wb * r_body_cam_;
  const Eigen::Vector3d offset_ned = r_wb * offset_body_m_;
  // The optical centre is offset_ned below (z > 0) or above the centre of origin.
  const double camera_altitude = altitude_m - offset_ned.z();
  if (camera_altitude < cfg_.min_altitude_m || camera_altitude > cfg_.max_altitude_m) return out;

  if (frame.channels() == 3) {
    cv::cvtColor(frame, work_, cv::COLOR_BGR2GRAY);
  } else {
    work_ = frame;
  }
  if (work_.cols != k_.width || work_.rows != k_.height) {
    cv::resize(work_, work_, cv::Size(k_.width, k_.height), 0, 0, cv::INTER_AREA);
  }
  work_.convertTo(grey_, CV_32F, 1.0 / 255);
  const double yaw = yaw_of(attitude.normalized());

  to_level_view(r_world_cam, have_keyframe_ && !rekey_ ? key_yaw_rad_ : yaw, level_);
  out.texture = texture_of(level_);
  if (out.texture < cfg_.min_texture) {
    out.verdict = VisualVerdict::kLowTexture;
    return out;
  }
  if (!have_keyframe_ || rekey_) {
    // The first usable frame is the origin; after a lost keyframe the position carries on
    // from the last one (what moved in between is not seen).
    const Eigen::Vector2d camera_ne = last_position_ne_ + offset_ned.head<2>();
    make_keyframe(r_world_cam, yaw, camera_ne, camera_altitude);
    out.verdict = VisualVerdict::kFirstFrame;
    out.new_keyframe = true;
    out.response = 1;
    return out;
  }

  smooth(level_, smoothed_);
  // The window is applied here, not by phaseCorrelate: at sizes that need no padding (160 x 90)
  // OpenCV multiplies its inputs by the window in place, which would wear the keyframe away.
  cv::multiply(smoothed_, window_, smoothed_);
  const cv::Point2d s = cv::phaseCorrelate(keyframe_, smoothed_, cv::noArray(), &out.response);
  out.shift_px = {s.x, s.y};
  if (out.response < cfg_.min_response || !std::isfinite(s.x) || !std::isfinite(s.y)) {
    out.verdict = VisualVerdict::kLowQuality;
    rekey_ = true;
    return out;
  }
  // The seabed point under the level camera's principal point in this frame was at c - s in the
  // keyframe: the optical centre moved by -s, scaled by the keyframe's altitude over the focal
  // length, in the level camera's axes.
  const Eigen::Vector3d moved_cam(-s.x * key_altitude_m_ / k_.fx, -s.y * key_altitude_m_ / k_.fy,
                                  0);
  const Eigen::Vector3d moved_ned = level_camera(key_yaw_rad_) * moved_cam;
  const Eigen::Vector2d camera_ne = key_camera_ne_ + moved_ned.head<2>();
  last_position_ne_ = camera_ne - offset_ned.head<2>();
  out.position_ne = last_position_ne_;
  out.verdict = VisualVerdict::kTracking;

  const double limit = cfg_.keyframe_shift_fraction * std::min(k_.width, k_.height);
  if (out.shift_px.norm() > limit ||
      std::abs(wrap_pi(yaw - key_yaw_rad_)) > cfg_.keyframe_yaw_deg * kRadPerDeg) {
    make_keyframe(r_world_cam, yaw, camera_ne, camera_altitude);
    out.new_keyframe = true;
  }
  return out;
}

}  // namespace scorpion::vehicle::nav
