#pragma once

#include <string>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/media/capture/CameraConfig.hpp"

namespace scorpion::server::video {

// The camera model a camera publishes: its calibration file `<dir>/<id>.yml` (written by
// `scorpion calibrate`) once there is one, its configured model otherwise. Read at each call
// (a file under a kilobyte), so a new calibration shows without a restart.
class CameraCalibration {
 public:
  struct Published {
    vehicle::image::CameraIntrinsics intrinsics;
    std::string source = "configured";  // or "calibrated"
    std::string error;  // why a calibration file that exists was not used; empty otherwise
  };

  explicit CameraCalibration(std::string dir) : dir_(std::move(dir)) {}

  [[nodiscard]] std::string path_for(const std::string& camera_id) const;
  // A calibration at another resolution of the same aspect ratio is scaled to the stream's; one
  // of another aspect ratio (a cropped mode) is not used, and `error` says so.
  [[nodiscard]] Published published(const vehicle::media::capture::CameraConfig& cfg) const;

 private:
  std::string dir_;
};

}  // namespace scorpion::server::video
