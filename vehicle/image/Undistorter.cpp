#include "vehicle/image/Undistorter.hpp"

#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::image {

bool Undistorter::prepare(const CameraIntrinsics& k, cv::Size frame) {
  if (!k.distorted() || k.width != frame.width || k.height != frame.height || !(k.fx > 0)) {
    return false;
  }
  if (ready_ && k.fx == k_.fx && k.fy == k_.fy && k.cx == k_.cx && k.cy == k_.cy &&
      k.distortion == k_.distortion && k.width == k_.width && k.height == k_.height) {
    return true;
  }
  k_ = k;
  map_x_.create(frame, CV_32FC1);
  map_y_.create(frame, CV_32FC1);
  for (int v = 0; v < frame.height; ++v) {
    auto* mx = map_x_.ptr<float>(v);
    auto* my = map_y_.ptr<float>(v);
    for (int u = 0; u < frame.width; ++u) {
      const cv::Point2f p = to_distorted(cv::Point2f(static_cast<float>(u), static_cast<float>(v)));
      mx[u] = p.x;
      my[u] = p.y;
    }
  }
  ready_ = true;
  return true;
}

void Undistorter::undistort(const cv::Mat& in, cv::Mat& out) const {
  cv::remap(in, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

cv::Point2f Undistorter::to_distorted(cv::Point2f ideal_px) const {
  const auto px = k_.project({(static_cast<double>(ideal_px.x) - k_.cx) / k_.fx,
                              (static_cast<double>(ideal_px.y) - k_.cy) / k_.fy, 1.0});
  return {static_cast<float>(px->x()), static_cast<float>(px->y())};
}

}  // namespace scorpion::vehicle::image
