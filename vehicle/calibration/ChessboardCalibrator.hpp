#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vehicle/calibration/BoardSpec.hpp"
#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::vehicle::calibration {

// How well one view fits the solved camera: the RMS distance in pixels between its found
// corners and the corners reprojected through the solution.
struct ViewError {
  std::string name;
  double rms_px = 0;
};

// A solved camera: square-ish pixels as found (fx and fy solved apart, so a real camera's
// anisotropy shows), the five distortion coefficients, the overall RMS reprojection error and
// each view's.
struct CalibrationResult {
  image::CameraIntrinsics intrinsics;
  double rms_px = 0;
  std::vector<ViewError> views;
  std::vector<std::string> rejected;  // views where the whole board was not found
  BoardSpec board;
  // Where the views' corners reached: their convex hull and its share of the image. Outside
  // it the lens model is extrapolated (and k3 in particular can be far off).
  std::vector<cv::Point2f> coverage_hull;
  double coverage_fraction = 0;
};

// Calibrates a camera from views of a chessboard (OpenCV: findChessboardCorners, cornerSubPix,
// calibrateCamera), the offline half of the console's guided calibration: views are added one
// by one (a view without the whole board is kept as rejected, not an error) and solved at once.
class ChessboardCalibrator {
 public:
  explicit ChessboardCalibrator(BoardSpec board) : board_(board) {}

  // Finds the board's inner corners in an 8-bit grey or BGR image, refined to sub-pixel;
  // false (and the view listed as rejected) when they are not all found. Throws
  // std::invalid_argument when the image's size differs from the first view's.
  bool add_view(const std::string& name, const cv::Mat& image);
  // The inner corners of a board in one image, refined; empty when not all were found.
  [[nodiscard]] std::vector<cv::Point2f> find_corners(const cv::Mat& image) const;

  [[nodiscard]] std::size_t view_count() const { return corners_.size(); }
  [[nodiscard]] const std::vector<std::string>& rejected() const { return rejected_; }

  // Solves the camera. Throws std::runtime_error naming what is missing when fewer than 3
  // views have the board (the solve needs several orientations).
  [[nodiscard]] CalibrationResult solve() const;

 private:
  BoardSpec board_;
  cv::Size size_;
  std::vector<std::string> names_;
  std::vector<std::vector<cv::Point2f>> corners_;
  std::vector<std::string> rejected_;
};

}  // namespace scorpion::vehicle::calibration
