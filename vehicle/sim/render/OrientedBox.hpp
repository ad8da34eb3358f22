#pragma once

#include <optional>

#include <Eigen/Core>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/sim/render/CameraMount.hpp"

namespace scorpion::vehicle::sim::render {

// An axis-aligned rectangle in image pixels (x right, y down), x0 <= x1, y0 <= y1.
struct ScreenRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] bool empty() const { return !(x1 > x0 && y1 > y0); }
  [[nodiscard]] double area() const { return empty() ? 0.0 : (x1 - x0) * (y1 - y0); }
  [[nodiscard]] ScreenRect clipped(double width, double height) const;
};

// A box in the world (NED) around an object: its centre, its local axes as the columns of a
// rotation (local -> world) and its half extents along them.
struct OrientedBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();

  // The smallest image rectangle holding the box's projection through the camera's lens,
  // unclipped by the image border.
  // The box is first cut by the plane `near_m` in front of the camera (edges crossing it are
  // split), so a box around the camera still has an honest rectangle; nothing when all of it
  // is behind that plane.
  [[nodiscard]] std::optional<ScreenRect> project(const image::CameraIntrinsics& k,
                                                  const CameraPose& cam,
                                                  double near_m = 0.02) const;
  // Fraction of a 5 x 5 x 5 grid of points through the box that lands in front of the camera
  // and inside the image: how much of the object the image border leaves in view.
  [[nodiscard]] double visible_fraction(const image::CameraIntrinsics& k,
                                        const CameraPose& cam) const;
};

}  // namespace scorpion::vehicle::sim::render
