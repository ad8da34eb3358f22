#pragma once

#include <cstdint>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::vehicle::nav {

struct VisualOdometryConfig {
  // Frames are downscaled to this width (the height keeps the aspect) before anything else.
  int work_width = 160;
  // Relative contrast of the high-passed frame (standard deviation over mean brightness) below
  // which the seabed is judged too featureless to track.
  double min_texture = 0.01;
  // Gaussian blur (sigma, work pixels) before correlating: the finest detail differs per view.
  double smoothing_px = 1.0;
  // Phase-correlation peak (0..1) below which a shift is not trusted.
  double min_response = 0.04;
  // A new keyframe once the view has moved this share of the frame's smaller side, or turned
  // keyframe_yaw_deg away from the keyframe's heading.
  double keyframe_shift_fraction = 0.15;
  double keyframe_yaw_deg = 8;
  // Altitudes of the camera above the seabed it works at.
  double min_altitude_m = 0.3;
  double max_altitude_m = 30;

  // Throws std::invalid_argument naming the field when a value is unusable.
  void validate() const;
};

enum class VisualVerdict {
  kTracking,    // the position below is new and trusted
  kFirstFrame,  // the first usable frame: it became the keyframe, the origin of the position
  kLowTexture,  // the seabed shows too little texture to track
  kLowQuality,  // texture, but the shift against the keyframe is ambiguous (re-keyed)
  kBadInput,    // wrong frame size or type, broken attitude, altitude out of range
};

std::string_view to_string(VisualVerdict v);

struct VisualOdometryResult {
  VisualVerdict verdict = VisualVerdict::kBadInput;
  // Horizontal position (north, east) of the vehicle's centre of origin in the odometry's frame:
  // where it was at the first usable frame, north and east as the attitude says.
  Eigen::Vector2d position_ne = Eigen::Vector2d::Zero();
  Eigen::Vector2d shift_px = Eigen::Vector2d::Zero();  // against the keyframe, work pixels
  double response = 0;                                 // phase-correlation peak
  double texture = 0;                                  // relative contrast of the high-passed frame
  bool new_keyframe = false;
  [[nodiscard]] bool trusted() const {
    return verdict == VisualVerdict::kTracking || verdict == VisualVerdict::kFirstFrame;
  }
};

// Visual odometry over a flat seabed from a down-looking camera: each frame is undistorted and
// rotated (the measured attitude) into a virtual level camera that keeps the keyframe's heading,
// so that the seabed's motion between the keyframe and the frame is a pure image translation,
// found by phase correlation on the windowed, downscaled grey frame; the camera's altitude turns
// pixels into metres. Against a keyframe rather than the previous frame, so that hovering adds no
// drift; a new keyframe only when the view has moved or turned enough. The correlation peak is the
// quality figure; a frame whose high-passed contrast is too low is judged too featureless.
// Pure: no clock, no threads; buffers are reused once the first frame has sized them.
class VisualOdometry {
 public:
  // k: the camera's intrinsics at the size of the frames it will be given; r_body_cam: camera
  // frame (x right, y down, z forward) -> body FRD; offset_body_m: the optical centre in body FRD.
  VisualOdometry(const image::CameraIntrinsics& k, const Eigen::Matrix3d& r_body_cam,
                 const Eigen::Vector3d& offset_body_m, const VisualOdometryConfig& cfg = {});

  // Forgets the keyframe; the next usable frame is the new origin.
  void reset();
  // frame: 8-bit BGR or grey at the intrinsics' size; attitude: body FRD -> NED when the frame
  // was exposed; altitude_m: the centre of origin's height above the seabed then.
  VisualOdometryResult add_frame(const cv::Mat& frame, const Eigen::Quaterniond& attitude,
                                 double altitude_m);

  [[nodiscard]] const VisualOdometryConfig& config() const { return cfg_; }
  [[nodiscard]] const image::CameraIntrinsics& work_intrinsics() const { return k_; }

 private:
  // Undistorts and rotates grey_ (work size) into the level camera of heading yaw_rad.
  void to_level_view(const Eigen::Matrix3d& r_world_cam, double yaw_rad, cv::Mat& out);
  [[nodiscard]] Eigen::Matrix3d level_camera(double yaw_rad) const;
  double texture_of(const cv::Mat& level);
  void smooth(const cv::Mat& level, cv::Mat& out) const;
  void make_keyframe(const Eigen::Matrix3d& r_world_cam, double yaw_rad,
                     const Eigen::Vector2d& camera_ne, double camera_altitude_m);

  VisualOdometryConfig cfg_;
  image::CameraIntrinsics k_;               // at the work size
  int frame_width_ = 0, frame_height_ = 0;  // what add_frame is given
  Eigen::Matrix3d r_body_cam_;
  Eigen::Vector3d offset_body_m_;
  cv::Mat k_cv_, dist_cv_, window_;
  cv::Mat work_, grey_, map_x_, map_y_, level_, blur_, smoothed_, keyframe_;
  bool have_keyframe_ = false;
  double key_yaw_rad_ = 0;
  Eigen::Vector2d key_camera_ne_ = Eigen::Vector2d::Zero();
  double key_altitude_m_ = 0;
  Eigen::Vector2d last_position_ne_ = Eigen::Vector2d::Zero();
  bool rekey_ = false;  // the last frame lost the keyframe: the next usable one replaces it
};

}  // namespace scorpion::vehicle::nav
