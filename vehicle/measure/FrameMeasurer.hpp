#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/measure/Caliper.hpp"
#include "vehicle/measure/ClickRefiner.hpp"

namespace scorpion::vehicle::measure {

// One clicked point as the caliper used it.
struct MeasuredPoint {
  Eigen::Vector2d clicked = Eigen::Vector2d::Zero();
  Eigen::Vector2d refined = Eigen::Vector2d::Zero();      // sub-pixel, in the picture as shown
  Eigen::Vector2d undistorted = Eigen::Vector2d::Zero();  // the lens undone (same fx, fy, cx, cy)
  ClickRefiner::Kind kind = ClickRefiner::Kind::kNone;
  double sigma_px = 1.0;
};

struct MeasuredLength {
  MeasuredPoint a, b;
  Length length;
};

struct FrameMeasurement {
  MeasuredPoint reference_a, reference_b;
  double reference_length_m = 0;
  double plane_distance_m = 0;
  std::vector<MeasuredLength> targets;
};

using PointPair = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

// The caliper on one picture, as the console, the REST API and `scorpion measure` use it:
// every click refined on the picture, the reference setting the scale, each target's length
// with its uncertainty. The picture may be at another resolution of the calibration's aspect
// ratio (the intrinsics are scaled to it).
class FrameMeasurer {
 public:
  explicit FrameMeasurer(const image::CameraIntrinsics& k, double max_tilt_deg = 10,
                         double click_sigma_px = 1.0);

  // Throws std::invalid_argument naming the field ("image", "reference", "reference_length_m",
  // "targets[i]") and what to do: an empty picture or one of another aspect ratio, a point
  // outside the picture, a reference under 5 px or a length that is not positive, no targets.
  [[nodiscard]] FrameMeasurement measure(const cv::Mat& bgr, const PointPair& reference,
                                         double reference_length_m,
                                         const std::vector<PointPair>& targets,
                                         bool refine = true) const;

 private:
  image::CameraIntrinsics k_;
  double max_tilt_deg_;
  double click_sigma_;
  ClickRefiner refiner_;
};

}  // namespace scorpion::vehicle::measure
