#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "vehicle/nav/VisualOdometry.hpp"
#include "vehicle/sim/SeabedCameraSensor.hpp"
#include "vehicle/sim/camera/SyntheticView.hpp"
#include "vehicle/sim/render/PreparedScene.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

namespace scorpion::vehicle::sim::camera {

struct SeabedOdometerConfig {
  double rate_hz = 10;      // frames per second of the down camera
  double latency_s = 0.05;  // exposure to result (readout and the odometry's work)
  int width = 160;          // the frame as rendered (the odometry works at this size)
  int height = 90;
  nav::VisualOdometryConfig odometry;

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

// The simulated down-looking camera with the vehicle's visual odometry behind it: renders
// CameraMount::down from the true pose on the camera's own schedule (from the time it is given,
// so a ManualClock runs it in simulated time), hands the frame to nav::VisualOdometry with the
// attitude and depth the sensors measured, and reports the result after its latency.
class SeabedOdometer final : public sim::SeabedCameraSensor {
 public:
  SeabedOdometer(std::shared_ptr<const render::PreparedScene> scene,
                 const SeabedOdometerConfig& config = {});

  void sample(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out) override;
  // The camera sees another scene from the next frame on (the odometry carries on: only what
  // it sees changes).
  void set_scene(std::shared_ptr<const render::PreparedScene> scene);

  // The newest reported result and how many frames were taken.
  [[nodiscard]] const nav::VisualOdometryResult& last() const { return reported_; }
  [[nodiscard]] std::int64_t frames() const { return frames_; }
  [[nodiscard]] std::int64_t trusted_frames() const { return trusted_frames_; }

 private:
  SeabedOdometerConfig cfg_;
  std::shared_ptr<const render::PreparedScene> scene_;
  std::unique_ptr<render::SyntheticCamera> camera_;
  nav::VisualOdometry odometry_;
  cv::Mat frame_;
  std::vector<GroundTruthObject> objects_;
  std::int64_t period_ns_ = 0;
  std::int64_t latency_ns_ = 0;
  bool started_ = false;
  std::int64_t next_ns_ = 0;
  // The frame being processed and the one reported.
  bool pending_ = false;
  std::int64_t pending_t_ns_ = 0;
  nav::VisualOdometryResult pending_result_;
  bool have_reported_ = false;
  std::int64_t reported_t_ns_ = 0;
  nav::VisualOdometryResult reported_;
  std::int64_t frames_ = 0;
  std::int64_t trusted_frames_ = 0;
};

}  // namespace scorpion::vehicle::sim::camera
