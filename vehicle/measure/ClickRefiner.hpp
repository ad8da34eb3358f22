#pragma once

#include <opencv2/core.hpp>

#include "vehicle/measure/WedgeCornerFitter.hpp"

namespace scorpion::vehicle::measure {

// Where an operator's click on a corner or an edge really is, to a fraction of a pixel: a
// click lands a pixel or two off (a finger on a tablet, a mouse on a moving picture), so the
// image is asked. A corner (two strong gradient directions) is refined with OpenCV's
// cornerSubPix, and where it is one wedge (a marker's corner) by the lines of its two edges
// (WedgeCornerFitter); an edge (one) moves the click across the edge onto its gradient peak
// (parabolic interpolation) and leaves it where it was along the edge; flat image keeps the click.
class ClickRefiner {
 public:
  enum class Kind { kCorner, kEdge, kNone };
  struct Refined {
    cv::Point2d point;
    Kind kind = Kind::kNone;
    // One-sigma position uncertainty in pixels: the refinement's for a corner, the click's
    // along an edge, the click's for a flat patch.
    double sigma_px = 1.0;
  };

  // click_sigma_px: how precise the operator's clicks are (1 px with a mouse on a still).
  explicit ClickRefiner(int radius_px = 6, double click_sigma_px = 1.0)
      : radius_(radius_px), click_sigma_(click_sigma_px) {}

  // grey: 8-bit single channel (BGR is converted). A click outside the image is kept as is.
  [[nodiscard]] Refined refine(const cv::Mat& image, cv::Point2d click) const;

 private:
  int radius_;
  double click_sigma_;
  WedgeCornerFitter wedge_;
};

}  // namespace scorpion::vehicle::measure
