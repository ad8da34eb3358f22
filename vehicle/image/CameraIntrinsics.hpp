#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

namespace scorpion::vehicle::image {

// A pinhole camera with square pixels and a Brown-Conrady lens (OpenCV's five coefficients):
// what /api/v1/cameras publishes and what the synthetic renderer, the calibration and the
// measurement tools project with. Camera frame: x right, y down, z forward (OpenCV's).
struct CameraIntrinsics {
  int width = 0;   // px
  int height = 0;  // px
  double fx = 0, fy = 0, cx = 0, cy = 0;
  // k1, k2, p1, p2, k3 (OpenCV's order) on normalised image coordinates; all zero: no lens
  // distortion.
  std::array<double, 5> distortion{};

  // Square pixels (fx = fy), principal point centred, so that the full horizontal field of view
  // through the lens (distortion included) is hfov_deg; the vertical one follows from the size.
  // Throws std::invalid_argument naming the bad value (a start-up path: config).
  static CameraIntrinsics from_fov(int width, int height, double hfov_deg,
                                   const std::array<double, 5>& distortion = {});

  // The fields of view through the lens: the angle between the rays of opposite image edges
  // through the principal point.
  [[nodiscard]] double hfov_deg() const;
  [[nodiscard]] double vfov_deg() const;
  [[nodiscard]] bool distorted() const;
  // Same camera at another resolution (focal lengths and principal point scaled with the
  // width; the lens is the same).
  [[nodiscard]] CameraIntrinsics scaled_to(int new_width, int new_height) const;
  // Pixel of a point in the camera frame through the lens; nothing when it is behind the
  // camera. A point beyond where the lens polynomial folds back lands far outside the image.
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_cam) const;
  // Unit ray through pixel (u, v), in the camera frame (the lens undone).
  [[nodiscard]] Eigen::Vector3d ray(double u, double v) const;
  // Ideal normalised coordinates (x/z, y/z) -> distorted normalised coordinates.
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& ideal) const;
  // Distorted normalised coordinates -> ideal ones (Newton on the model, a few iterations).
  [[nodiscard]] Eigen::Vector2d undistort(const Eigen::Vector2d& distorted) const;
  // A pixel of this image -> where the same ray meets an undistorted image with the same
  // fx, fy, cx, cy.
  [[nodiscard]] Eigen::Vector2d undistort_pixel(double u, double v) const;
};

}  // namespace scorpion::vehicle::image
