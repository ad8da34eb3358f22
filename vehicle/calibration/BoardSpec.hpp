#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace scorpion::vehicle::calibration {

// A chessboard as the calibration sees it: its inner corners across and down (OpenCV's
// pattern size) and the side of a square in metres.
struct BoardSpec {
  int inner_cols = 9;
  int inner_rows = 6;
  double square_m = 0.025;

  // "9x6" and a square size -> a spec; an error naming what is wrong otherwise.
  static std::optional<BoardSpec> parse(const std::string& size, double square_m,
                                        std::string& error);
  // The inner corners in the board's plane (z = 0), row by row, as findChessboardCorners
  // orders them.
  [[nodiscard]] std::vector<cv::Point3f> object_points() const;
  [[nodiscard]] cv::Size pattern() const { return {inner_cols, inner_rows}; }
};

}  // namespace scorpion::vehicle::calibration
