#pragma once

#include <optional>

#include <opencv2/core.hpp>

namespace scorpion::vehicle::measure {

// Where the corner of a straight-edged object (a marker's, a plate's, a box's: one bright or
// dark wedge against its ground) is, to a few hundredths of a pixel: each of its two edges is
// found across many profiles along it (the point where the intensity is half-way between the
// two sides), a line is fitted through each, and the corner is where they meet. cornerSubPix
// looks at every gradient in its window, so the texture of the ground around a small object
// pulls it by tenths of a pixel; the edges' own lines do not see the ground.
class WedgeCornerFitter {
 public:
  struct Corner {
    cv::Point2d point;
    // One sigma (px): the two lines' offset errors from their residuals, plus a floor.
    double sigma_px = 0;
    double angle_deg = 0;  // the wedge's opening
  };

  // reach_px: how far along each edge the profiles go from the corner.
  explicit WedgeCornerFitter(double reach_px = 16) : reach_(reach_px) {}

  // grey: 8-bit single channel. Empty when there is no single wedge at start (a saddle, as a
  // chessboard's corner, too little contrast, clutter, too near the border) or when the lines
  // meet more than max_move_px from start.
  [[nodiscard]] std::optional<Corner> fit(const cv::Mat& grey, cv::Point2d start,
                                          double max_move_px) const;

 private:
  double reach_;
};

}  // namespace scorpion::vehicle::measure
