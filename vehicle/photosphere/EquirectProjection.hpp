#pragma once

#include <Eigen/Core>

namespace scorpion::vehicle::photosphere {

// The equirectangular (2:1) picture of the whole sphere around the camera: a column is a
// heading (north in the middle, east to the right), a row an elevation (up at the top). World
// frame NED, like the vehicle's, so the sweep's headings are the picture's columns. Pure.
class EquirectProjection {
 public:
  explicit EquirectProjection(int width);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return width_ / 2; }
  // Pixels per radian along both axes.
  [[nodiscard]] double scale() const { return scale_; }

  // Heading (rad, 0 north, east positive) and elevation (rad, up positive) of a column and row
  // (pixel centres; columns may lie outside 0..width-1, the heading then goes round).
  [[nodiscard]] double heading_of(double col) const;
  [[nodiscard]] double elevation_of(double row) const;
  [[nodiscard]] double col_of(double heading_rad) const;
  [[nodiscard]] double row_of(double elevation_rad) const;
  // Unit direction in NED.
  [[nodiscard]] static Eigen::Vector3d direction(double heading_rad, double elevation_rad);
  // Heading and elevation of a direction in NED (need not be unit).
  [[nodiscard]] static double heading(const Eigen::Vector3d& ned);
  [[nodiscard]] static double elevation(const Eigen::Vector3d& ned);
  // An angle wrapped into [-pi, pi).
  [[nodiscard]] static double wrap(double rad);

 private:
  int width_;
  double scale_;
};

}  // namespace scorpion::vehicle::photosphere
