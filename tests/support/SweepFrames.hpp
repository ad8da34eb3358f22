#pragma once

#include <vector>

#include <Eigen/Core>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/photosphere/PhotosphereStitcher.hpp"

namespace scorpion::tests {

// A slow 360-degree yaw sweep of the simulator's front camera over the default scene, rendered
// frame by frame, with each frame's true camera rotation; the stitcher's priors are the truth
// with the errors a compass and an AHRS would add (seeded).
class SweepFrames {
 public:
  struct Options {
    int frames = 36;
    int width = 640;
    int height = 360;
    double altitude_m = 2.5;
    double yaw_noise_deg = 3.0;   // the prior's heading error (1 sigma)
    double tilt_noise_deg = 0.3;  // its roll and pitch errors
    unsigned seed = 1;
  };

  explicit SweepFrames(const Options& options);

  [[nodiscard]] const std::vector<vehicle::photosphere::SphereFrame>& frames() const {
    return frames_;
  }
  [[nodiscard]] const std::vector<Eigen::Matrix3d>& truth() const { return truth_; }
  [[nodiscard]] const vehicle::image::CameraIntrinsics& camera() const { return camera_; }
  // The true heading of frame i's optical axis, degrees.
  [[nodiscard]] double heading_deg(std::size_t i) const;

 private:
  std::vector<vehicle::photosphere::SphereFrame> frames_;
  std::vector<Eigen::Matrix3d> truth_;
  vehicle::image::CameraIntrinsics camera_;
};

}  // namespace scorpion::tests
