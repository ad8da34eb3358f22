#include "vehicle/calibration/ChessboardCalibrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::calibration {

std::vector<cv::Point2f> ChessboardCalibrator::find_corners(const cv::Mat& image) const {
  if (image.empty() || image.depth() != CV_8U) return {};
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 1) {
    grey = image;
  } else {
    return {};
  }
  std::vector<cv::Point2f> corners;
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (!cv::findChessboardCorners(grey, board_.pattern(), corners, flags)) return {};
  // The refinement window must stay inside one square's neighbourhood: half the shortest
  // distance between neighbouring corners, 2..11 px.
  double nearest = 1e9;
  for (int r = 0; r < board_.inner_rows; ++r) {
    for (int c = 0; c < board_.inner_cols; ++c) {
      const int index = r * board_.inner_cols + c;
      const auto i = static_cast<std::size_t>(index);
      if (c + 1 < board_.inner_cols)
        nearest = std::min(nearest, cv::norm(corners[i] - corners[i + 1]));
      if (r + 1 < board_.inner_rows) {
        nearest = std::min(
            nearest,
            cv::norm(corners[i] - corners[i + static_cast<std::size_t>(board_.inner_cols)]));
      }
    }
  }
  const int half = std::clamp(static_cast<int>(nearest / 2) - 1, 2, 11);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 60, 1e-4));
  return corners;
}

bool ChessboardCalibrator::add_view(const std::string& name, const cv::Mat& image) {
  if (!corners_.empty() || !rejected_.empty()) {
    if (image.size() != size_) {
      throw std::invalid_argument("view '" + name + "' is " + std::to_string(image.cols) + "x" +
                                  std::to_string(image.rows) + " but the first view was " +
                                  std::to_string(size_.width) + "x" + std::to_string(size_.height) +
                                  ": calibrate one camera at one resolution at a time");
    }
  } else {
    size_ = image.size();
  }
  auto corners = find_corners(image);
  if (corners.empty()) {
    rejected_.push_back(name);
    return false;
  }
  names_.push_back(name);
  corners_.push_back(std::move(corners));
  return true;
}

CalibrationResult ChessboardCalibrator::solve() const {
  if (corners_.size() < 3) {
    throw std::runtime_error("the board (" + std::to_string(board_.inner_cols) + "x" +
                             std::to_string(board_.inner_rows) + " inner corners) was found in " +
                             std::to_string(corners_.size()) + " of " +
                             std::to_string(corners_.size() + rejected_.size()) +
                             " views; at least 3 (better 10-20, tilted different ways) are needed");
  }
  const std::vector<std::vector<cv::Point3f>> object(corners_.size(), board_.object_points());
  cv::Mat camera, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  const double rms = cv::calibrateCamera(
      object, corners_, size_, camera, dist, rvecs, tvecs, 0,
      cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-12));
  CalibrationResult out;
  out.board = board_;
  out.rms_px = rms;
  out.rejected = rejected_;
  auto& k = out.intrinsics;
  k.width = size_.width;
  k.height = size_.height;
  k.fx = camera.at<double>(0, 0);
  k.fy = camera.at<double>(1, 1);
  k.cx = camera.at<double>(0, 2);
  k.cy = camera.at<double>(1, 2);
  for (int i = 0; i < 5 && i < static_cast<int>(dist.total()); ++i) {
    k.distortion[static_cast<std::size_t>(i)] = dist.at<double>(i);
  }
  std::vector<cv::Point2f> all;
  for (const auto& c : corners_) all.insert(all.end(), c.begin(), c.end());
  cv::convexHull(all, out.coverage_hull);
  out.coverage_fraction = cv::contourArea(out.coverage_hull) / (static_cast<double>(size_.area()));
  for (std::size_t v = 0; v < corners_.size(); ++v) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object[v], rvecs[v], tvecs[v], camera, dist, projected);
    double sum = 0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
      const cv::Point2f d = projected[i] - corners_[v][i];
      sum += static_cast<double>(d.dot(d));
    }
    out.views.push_back({names_[v], std::sqrt(sum / static_cast<double>(projected.size()))});
  }
  return out;
}

}  // namespace scorpion::vehicle::calibration
