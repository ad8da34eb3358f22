#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "vehicle/photosphere/FeatureFinder.hpp"

namespace scorpion::vehicle::photosphere {

// Putative matches between two frames' ORB features: FLANN's LSH index (binary descriptors,
// approximate nearest neighbours) per frame, Lowe's ratio test on the two nearest, and one match
// per feature of the other frame (the closest wins). Geometry comes later (RotationRansac).
class PairMatcher {
 public:
  explicit PairMatcher(double ratio = 0.75) : ratio_(ratio) {}

  // Builds the LSH index of every frame once.
  void index(const std::vector<FrameFeatures>& frames);
  // Matches of frame i's features in frame j: (index in i, index in j).
  [[nodiscard]] std::vector<std::pair<int, int>> match(const std::vector<FrameFeatures>& frames,
                                                       int i, int j) const;

 private:
  double ratio_;
  std::vector<std::shared_ptr<cv::DescriptorMatcher>> indexes_;
};

}  // namespace scorpion::vehicle::photosphere
