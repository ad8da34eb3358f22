#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace scorpion::vehicle::photosphere {

// One feature seen by two cameras that only turned between the shots: its unit ray in the first
// camera's frame (a) and in the second's (b), so that a = R * b.
struct RayPair {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
};

// The rotation between two views of a camera turning about its centre, from matched rays with
// outliers: RANSAC on two-ray samples (the smallest set that fixes a rotation), then a Kabsch
// fit on the inliers. A homography would also fit planar scenes seen from two places; a
// rotation is the model of a yaw sweep, with three unknowns instead of eight. Pure and seeded.
class RotationRansac {
 public:
  struct Result {
    bool ok = false;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();  // a = r * b
    std::vector<int> inliers;                         // indices into the pairs
    double rms_rad = 0;                               // over the inliers
  };

  // threshold_rad: the angle between a and r * b under which a pair is an inlier (about two
  // pixels over the focal length).
  explicit RotationRansac(double threshold_rad, int max_iterations = 500, std::uint32_t seed = 1)
      : threshold_(threshold_rad), max_iterations_(max_iterations), seed_(seed) {}

  [[nodiscard]] Result estimate(const std::vector<RayPair>& pairs) const;

  // The least-squares rotation with a = r * b over the given pairs (Kabsch, SVD); identity for
  // fewer than two.
  static Eigen::Matrix3d kabsch(const std::vector<RayPair>& pairs, const std::vector<int>& use);

 private:
  double threshold_;
  int max_iterations_;
  std::uint32_t seed_;
};

}  // namespace scorpion::vehicle::photosphere
