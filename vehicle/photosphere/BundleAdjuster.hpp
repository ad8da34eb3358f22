#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace scorpion::vehicle::photosphere {

// One verified match between frames i and j: the feature's pixel in each, lens undone and
// relative to the principal point (so that its ray is (x / f, y / f, 1)).
struct BundleMatch {
  int i = 0;
  int j = 0;
  Eigen::Vector2d xi;
  Eigen::Vector2d xj;
};

// Every frame's rotation (camera -> world) and the shared focal length of a camera turning
// about its centre, refined together so that the rays of every match meet (Levenberg-Marquardt
// on the ray differences in pixels, Huber-weighted, analytic structure, numeric derivatives per
// match). A prior per frame (the vehicle's attitude) pulls each rotation towards it with its own
// sigma, which fixes the gauge and keeps a textureless gap from twisting the sweep; without any
// prior the first frame is held. Pure: no images.
class BundleAdjuster {
 public:
  struct Options {
    double huber_px = 2.0;           // residuals above it are down-weighted
    double prior_sigma_rad = 0.035;  // ~2 deg: a compass's heading, an AHRS's roll and pitch
    bool refine_focal = false;
    int max_iterations = 30;
  };
  struct Result {
    int iterations = 0;
    double initial_rms_px = 0;
    double final_rms_px = 0;
    // Per match, the final residual in pixels (for per-pair figures such as the loop's).
    std::vector<double> residual_px;
  };

  BundleAdjuster() : BundleAdjuster(Options{}) {}
  explicit BundleAdjuster(Options options) : options_(options) {}

  // rotations: initial values in, refined out; focal likewise (pixels). priors: one per frame or
  // empty.
  Result adjust(std::vector<Eigen::Matrix3d>& rotations, double& focal,
                const std::vector<std::optional<Eigen::Matrix3d>>& priors,
                const std::vector<BundleMatch>& matches) const;

  // The rotation exp([w]x) (Rodrigues) and its inverse, the axis-angle vector of a rotation.
  static Eigen::Matrix3d exp(const Eigen::Vector3d& w);
  static Eigen::Vector3d log(const Eigen::Matrix3d& r);

 private:
  Options options_;
};

}  // namespace scorpion::vehicle::photosphere
