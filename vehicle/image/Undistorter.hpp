#pragma once

#include <opencv2/core.hpp>

#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::vehicle::image {

// Turns a camera's (distorted) frames into the undistorted picture a pinhole with the same
// fx, fy, cx, cy would give, and points of that picture back: for code whose geometry assumes
// straight lines stay straight (shape checks, an undistorted view of a stream). The remap
// table is built once per camera model and size.
class Undistorter {
 public:
  // Builds the table for k when it is not the one in use; false (nothing to do) when k has
  // no distortion or its size is not the frame's.
  bool prepare(const CameraIntrinsics& k, cv::Size frame);
  // Requires a successful prepare() for this frame's size.
  void undistort(const cv::Mat& in, cv::Mat& out) const;
  // A point of the undistorted picture -> the same ray's point in the camera's frame.
  [[nodiscard]] cv::Point2f to_distorted(cv::Point2f ideal_px) const;

 private:
  CameraIntrinsics k_;
  bool ready_ = false;
  cv::Mat map_x_, map_y_;
};

}  // namespace scorpion::vehicle::image
