#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace scorpion::vehicle::photosphere {

// A frame's ORB features: keypoints and their binary descriptors.
struct FrameFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_8U, one 32-byte row per keypoint
};

// ORB on a frame's grey image, spread over the picture (a grid of cells, each keeping its
// strongest corners) so that a bright patch of seabed cannot take every feature and leave the
// frame's overlaps with its neighbours without any.
class FeatureFinder {
 public:
  explicit FeatureFinder(int features = 1500, int grid_cols = 4, int grid_rows = 3)
      : features_(features), cols_(grid_cols), rows_(grid_rows) {}

  [[nodiscard]] FrameFeatures find(const cv::Mat& bgr) const;

 private:
  int features_;
  int cols_;
  int rows_;
};

}  // namespace scorpion::vehicle::photosphere
