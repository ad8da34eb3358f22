#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::vehicle::photosphere {

// One photograph of a sweep and, when the vehicle took it, where the camera looked then
// (camera x right, y down, z forward -> NED, from the attitude and the camera's mount).
struct SphereFrame {
  cv::Mat bgr;
  std::optional<Eigen::Matrix3d> r_world_cam;
};

// What the stitcher made of each frame.
struct FrameSolution {
  bool placed = false;         // matched to the others and on the picture
  double heading_deg = 0;      // of the optical axis, 0 north, east positive
  double elevation_deg = 0;    // of the optical axis, up positive
  double prior_error_deg = 0;  // angle between the solved rotation and the prior (0 without)
  int matched_pairs = 0;
  std::array<double, 3> gain{1, 1, 1};
};

struct StitchResult {
  bool ok = false;
  std::string error;  // what went wrong and what to do, when not ok
  cv::Mat pano;       // equirectangular, 2:1, CV_8UC3
  std::vector<FrameSolution> frames;
  int pairs = 0;             // verified pairs of overlapping frames
  double focal_px = 0;       // solved (or given) focal length at the frames' size
  double rms_px = 0;         // bundle adjustment residual over every inlier match
  bool loop_closed = false;  // the last frame joined the first and the sweep went all round
  double loop_rms_px = 0;    // the residual over the last-to-first pair
  double coverage_deg = 0;   // headings covered by placed frames
};

// The photosphere pipeline: ORB features (FeatureFinder), FLANN LSH matching with a ratio test
// (PairMatcher), a rotation per overlapping pair by RANSAC (RotationRansac), initial rotations
// from the vehicle's attitude (or chained through the best pairs when the photos carry none),
// bundle adjustment of every rotation and the focal length (BundleAdjuster), the spherical warp
// onto an equirectangular picture (SphereWarper), exposure compensation (ExposureGains) and
// multi-band blending round the loop (SphereBlender). The choices (which pairs, how many
// inliers make a pair, when the loop is closed) are made here.
class PhotosphereStitcher {
 public:
  struct Options {
    // The camera, when known (the vehicle's, calibrated or from its lens preset); photos of
    // an unknown camera get their focal length from the pairs' homographies.
    std::optional<image::CameraIntrinsics> camera;
    int max_width = 4096;  // the picture's width at most (its height is half)
    int features = 1500;
    double ratio = 0.75;
    int min_inliers = 20;
    int bands = 5;
    double prior_sigma_deg = 2.0;
  };
  // stage (features, matching, adjusting, warping, blending) and how far the whole is, 0..1.
  using Progress = std::function<void(std::string_view stage, double fraction)>;

  PhotosphereStitcher() : PhotosphereStitcher(Options{}) {}
  explicit PhotosphereStitcher(const Options& options) : options_(options) {}

  [[nodiscard]] StitchResult stitch(const std::vector<SphereFrame>& frames,
                                    const Progress& progress = {}) const;

 private:
  Options options_;
};

}  // namespace scorpion::vehicle::photosphere
