#include "vehicle/calibration/CalibrationFile.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

#include <opencv2/core.hpp>

namespace scorpion::vehicle::calibration {

bool CalibrationFile::save(const std::string& path, const CalibrationResult& r,
                           std::string& error) {
  const std::string tmp = path + ".tmp.yml";
  try {
    cv::FileStorage fs(tmp, cv::FileStorage::WRITE);
    if (!fs.isOpened()) {
      error = "cannot write " + tmp + ": check that its folder exists and is writable";
      return false;
    }
    const auto& k = r.intrinsics;
    fs << "image_width" << k.width << "image_height" << k.height;
    fs << "camera_matrix" << cv::Mat(cv::Matx33d(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1));
    fs << "distortion_coefficients"
       << cv::Mat(1, 5, CV_64F, const_cast<double*>(k.distortion.data())).clone();
    fs << "distortion_model"
       << "brown_conrady_k1_k2_p1_p2_k3";
    fs << "rms_px" << r.rms_px;
    fs << "views" << static_cast<int>(r.views.size());
    fs << "board_inner_corners"
       << (std::to_string(r.board.inner_cols) + "x" + std::to_string(r.board.inner_rows));
    fs << "board_square_m" << r.board.square_m;
    fs.release();
  } catch (const std::exception& e) {
    error = "cannot write " + tmp + ": " + e.what();
    return false;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot rename " + tmp + " to " + path;
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

std::optional<image::CameraIntrinsics> CalibrationFile::load(const std::string& path,
                                                             std::string& error) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) {
      error = "cannot read " + path;
      return std::nullopt;
    }
    image::CameraIntrinsics k;
    cv::Mat m, d;
    fs["image_width"] >> k.width;
    fs["image_height"] >> k.height;
    fs["camera_matrix"] >> m;
    fs["distortion_coefficients"] >> d;
    if (k.width < 16 || k.height < 16) {
      error = path + ": image_width and image_height must be at least 16 px";
      return std::nullopt;
    }
    if (m.rows != 3 || m.cols != 3 || m.type() != CV_64F) {
      error = path + ": camera_matrix must be a 3x3 matrix of doubles";
      return std::nullopt;
    }
    if (d.total() < 4 || d.total() > 14 || d.type() != CV_64F) {
      error = path + ": distortion_coefficients must be 4-14 doubles (k1, k2, p1, p2[, k3...])";
      return std::nullopt;
    }
    if (d.total() > 5) {
      for (std::size_t i = 5; i < d.total(); ++i) {
        if (d.at<double>(static_cast<int>(i)) != 0) {
          error = path + ": only the 5-coefficient model (k1, k2, p1, p2, k3) is supported";
          return std::nullopt;
        }
      }
    }
    k.fx = m.at<double>(0, 0);
    k.fy = m.at<double>(1, 1);
    k.cx = m.at<double>(0, 2);
    k.cy = m.at<double>(1, 2);
    for (std::size_t i = 0; i < 5 && i < d.total(); ++i) {
      k.distortion[i] = d.at<double>(static_cast<int>(i));
    }
    const bool finite = std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) &&
                        std::isfinite(k.cy) && k.fx > 0 && k.fy > 0;
    if (!finite) {
      error = path + ": camera_matrix needs positive, finite fx and fy";
      return std::nullopt;
    }
    return k;
  } catch (const std::exception& e) {
    error = path + ": " + e.what();
    return std::nullopt;
  }
}

}  // namespace scorpion::vehicle::calibration
