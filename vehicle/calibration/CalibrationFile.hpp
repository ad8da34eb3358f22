#pragma once

#include <optional>
#include <string>

#include "vehicle/calibration/ChessboardCalibrator.hpp"
#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::vehicle::calibration {

// A camera's calibration on disk as OpenCV YAML (cv::FileStorage: camera_matrix,
// distortion_coefficients, image_width, image_height, plus the RMS and the board), readable by
// any OpenCV program; the cameras publish it in place of their configured model.
class CalibrationFile {
 public:
  // Writes atomically (a temporary file renamed over the old); false with `error` naming the
  // path and why.
  static bool save(const std::string& path, const CalibrationResult& result, std::string& error);
  // The intrinsics in a file; nothing with `error` naming the path and the missing or bad key.
  static std::optional<image::CameraIntrinsics> load(const std::string& path, std::string& error);
};

}  // namespace scorpion::vehicle::calibration
