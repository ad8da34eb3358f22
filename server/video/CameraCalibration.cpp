#include "server/video/CameraCalibration.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "vehicle/calibration/CalibrationFile.hpp"

namespace scorpion::server::video {

std::string CameraCalibration::path_for(const std::string& camera_id) const {
  return (std::filesystem::path(dir_) / (camera_id + ".yml")).string();
}

CameraCalibration::Published CameraCalibration::published(
    const vehicle::media::capture::CameraConfig& cfg) const {
  Published p;
  p.intrinsics = cfg.intrinsics();
  if (dir_.empty()) return p;
  const std::string path = path_for(cfg.id);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return p;
  std::string error;
  const auto k = vehicle::calibration::CalibrationFile::load(path, error);
  if (!k) {
    p.error = error;
    return p;
  }
  const double aspect = static_cast<double>(k->width) / k->height;
  const double stream = static_cast<double>(cfg.width) / cfg.height;
  if (std::abs(aspect / stream - 1) > 0.005) {
    p.error = path + ": calibrated at " + std::to_string(k->width) + "x" +
              std::to_string(k->height) + ", another aspect ratio than the stream's " +
              std::to_string(cfg.width) + "x" + std::to_string(cfg.height) +
              "; calibrate at the stream's resolution";
    return p;
  }
  try {
    p.intrinsics = k->scaled_to(cfg.width, cfg.height);
  } catch (const std::invalid_argument& e) {
    p.error = path + ": " + e.what();
    return p;
  }
  p.source = "calibrated";
  return p;
}

}  // namespace scorpion::server::video
