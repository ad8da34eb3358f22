#include "vehicle/photosphere/FeatureFinder.hpp"

#include <algorithm>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::photosphere {

FrameFeatures FeatureFinder::find(const cv::Mat& bgr) const {
  FrameFeatures out;
  if (bgr.empty()) return out;
  cv::Mat grey;
  if (bgr.channels() == 3) {
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = bgr;
  }
  // Detect generously, then keep the strongest per grid cell.
  auto orb = cv::ORB::create(features_ * 3, 1.2F, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 10);
  std::vector<cv::KeyPoint> all;
  orb->detect(grey, all);
  const int cells = cols_ * rows_;
  const auto per_cell = static_cast<std::size_t>(std::max(1, features_ / cells));
  std::vector<std::vector<cv::KeyPoint>> grid(static_cast<std::size_t>(cells));
  for (const auto& kp : all) {
    const int cx = std::clamp(
        static_cast<int>(kp.pt.x * static_cast<float>(cols_) / static_cast<float>(grey.cols)), 0,
        cols_ - 1);
    const int cy = std::clamp(
        static_cast<int>(kp.pt.y * static_cast<float>(rows_) / static_cast<float>(grey.rows)), 0,
        rows_ - 1);
    const int cell = cy * cols_ + cx;
    grid[static_cast<std::size_t>(cell)].push_back(kp);
  }
  std::vector<cv::KeyPoint> kept;
  for (auto& cell : grid) {
    std::sort(cell.begin(), cell.end(),
              [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.response > b.response; });
    if (cell.size() > per_cell) cell.resize(per_cell);
    kept.insert(kept.end(), cell.begin(), cell.end());
  }
  orb->compute(grey, kept, out.descriptors);
  out.keypoints = std::move(kept);
  return out;
}

}  // namespace scorpion::vehicle::photosphere
