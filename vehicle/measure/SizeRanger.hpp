#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::vehicle::measure {

// A range from an object's known size, with its one-sigma error and where the error comes from.
struct SizeRange {
  double range_m = 0;         // camera centre to the object's centre
  double sigma_m = 0;         // one sigma: the two parts below together
  double pixels_m = 0;        // the image points' (box edges', corners') pixel error
  double size_m = 0;          // the known size's tolerance
  bool from_corners = false;  // from a square's four corners, not from a box
};

// The range to an object of known physical size from where it lies in one picture: its box's
// angular extent (the lens undone, the angle between the rays of opposite edges, so an object
// off the axis is not taken as farther than it is) or, far better, the four corners of a square
// plate (a homography from the plate to the undistorted picture: the plate's pose, whatever its
// tilt, so foreshortening costs nothing). Every range carries a one-sigma error from the pixel
// error of its image points (propagated through the geometry numerically) and the size's
// tolerance. Pure: no pictures, no clocks.
class SizeRanger {
 public:
  struct Config {
    double box_edge_sigma_px = 1.0;  // a box's edge: where the outline fades into the ground
    double corner_sigma_px = 0.5;    // a keypoint on a sharp corner
    double size_tolerance = 0.01;    // relative, one sigma: how true the configured size is
    double edge_margin_px = 1.0;     // a box edge this close to the frame's border is clipped
  };

  // Throws std::invalid_argument naming the field when the camera or a sigma is not usable.
  explicit SizeRanger(const image::CameraIntrinsics& k);
  SizeRanger(const image::CameraIntrinsics& k, const Config& config);

  // box: x0, y0, x1, y1 in the picture's pixels (the lens not undone); size_m: the object's
  // extent across its larger side as it faces the camera. An axis the frame clips is not used
  // (its extent is not the object's); nothing when both are clipped, the box is under 2 px or
  // size_m is not positive (or the box is upside down).
  [[nodiscard]] std::optional<SizeRange> from_box(const std::array<double, 4>& box,
                                                  double size_m) const;
  // corners: a square plate's four corners in the picture's pixels, in order around it (either
  // way); side_m: its side. Nothing when they are not a convex quadrilateral of at least 4 px
  // a side or side_m is not positive.
  [[nodiscard]] std::optional<SizeRange> from_square(const std::array<Eigen::Vector2d, 4>& corners,
                                                     double side_m) const;

  [[nodiscard]] const image::CameraIntrinsics& camera() const { return k_; }

 private:
  [[nodiscard]] Eigen::Vector3d ray(const Eigen::Vector2d& px) const;
  [[nodiscard]] std::optional<double> box_range(const std::array<double, 4>& box, bool horizontal,
                                                double size_m) const;
  [[nodiscard]] std::optional<double> square_range(const std::array<Eigen::Vector2d, 4>& corners,
                                                   double side_m) const;
  [[nodiscard]] SizeRange finish(double range_m, double pixel_variance_m2, bool corners) const;

  image::CameraIntrinsics k_;
  Config config_;
};

}  // namespace scorpion::vehicle::measure
