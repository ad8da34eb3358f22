#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/photosphere/EquirectProjection.hpp"

namespace scorpion::vehicle::photosphere {

// A frame on the sphere: its footprint on the equirectangular picture from column x0 (which may
// run past the right edge; it goes round) and row y0, the warped pixels, where they are valid
// and how far each is from the frame's edges (1 in the middle, 0 on an edge: the seams go where
// neither frame is near its border).
struct WarpedFrame {
  int x0 = 0;
  int y0 = 0;
  cv::Mat bgr;    // CV_8UC3
  cv::Mat mask;   // CV_8U, 255 where the frame sees the pixel
  cv::Mat score;  // CV_32F
};

// The spherical warp: every pixel of the frame's footprint on the equirectangular picture asks
// which ray it is, turns it into the camera (the frame's rotation) and samples the frame through
// the camera's lens (distortion included), bilinear.
class SphereWarper {
 public:
  explicit SphereWarper(EquirectProjection projection) : projection_(projection) {}

  // r_world_cam: camera (x right, y down, z forward) -> NED.
  [[nodiscard]] WarpedFrame warp(const cv::Mat& bgr, const image::CameraIntrinsics& k,
                                 const Eigen::Matrix3d& r_world_cam) const;

 private:
  EquirectProjection projection_;
};

}  // namespace scorpion::vehicle::photosphere
