#pragma once

#include <Eigen/Core>

#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::vehicle::measure {

// Two clicked image points (distorted pixels, as shown) and their one-sigma uncertainty.
struct Segment {
  Eigen::Vector2d a_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d b_px = Eigen::Vector2d::Zero();
  double sigma_a_px = 1.0;
  double sigma_b_px = 1.0;
};

// A length with its expected error and where the error comes from (one sigma, metres).
struct Length {
  double length_m = 0;
  double sigma_m = 0;
  double click_m = 0;      // the target's two points
  double scale_m = 0;      // the reference's two points, through the scale
  double obliquity_m = 0;  // the plane not facing the camera squarely (up to max_tilt_deg)
};

// The underwater caliper, pure: a reference of known length in a plane sets the scale there,
// then lengths of other things in the same plane follow. Every point is undistorted through
// the camera's lens first (a length measured near the edge of a wide lens's picture is
// otherwise several percent short). The plane is taken as facing the camera; how far it may
// be tilted (max_tilt_deg) bounds the obliquity part of each result's error.
class Caliper {
 public:
  // Throws std::invalid_argument when the reference is under 5 px long or its length not
  // positive: no scale can come from it.
  Caliper(const image::CameraIntrinsics& k, const Segment& reference, double reference_length_m,
          double max_tilt_deg = 10);

  // Distance along the optical axis to the reference's plane (m): the known size over its
  // angular size.
  [[nodiscard]] double plane_distance_m() const { return distance_m_; }
  [[nodiscard]] Length measure(const Segment& target) const;

  // The distance to an object of known size spanning a_px..b_px, from the intrinsics alone.
  static double distance_from_size(const image::CameraIntrinsics& k, const Eigen::Vector2d& a_px,
                                   const Eigen::Vector2d& b_px, double size_m);

 private:
  [[nodiscard]] Eigen::Vector2d ideal(const Eigen::Vector2d& px) const;

  image::CameraIntrinsics k_;
  Segment ref_;
  double ref_length_m_;
  double tan_tilt_, cos_tilt_;
  double ref_span_;  // normalised length of the reference
  double distance_m_;
};

}  // namespace scorpion::vehicle::measure
