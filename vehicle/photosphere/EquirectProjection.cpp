#include "vehicle/photosphere/EquirectProjection.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::photosphere {

namespace {
constexpr double kPi = std::numbers::pi;
}

EquirectProjection::EquirectProjection(int width) : width_(width) {
  if (width < 16 || width % 2 != 0) {
    throw std::invalid_argument("equirectangular width " + std::to_string(width) +
                                " must be even and at least 16 pixels");
  }
  scale_ = width / (2 * kPi);
}

double EquirectProjection::heading_of(double col) const {
  return (col + 0.5) / scale_ - kPi;
}
double EquirectProjection::elevation_of(double row) const {
  return kPi / 2 - (row + 0.5) / scale_;
}
double EquirectProjection::col_of(double heading_rad) const {
  return (heading_rad + kPi) * scale_ - 0.5;
}
double EquirectProjection::row_of(double elevation_rad) const {
  return (kPi / 2 - elevation_rad) * scale_ - 0.5;
}

Eigen::Vector3d EquirectProjection::direction(double heading_rad, double elevation_rad) {
  const double c = std::cos(elevation_rad);
  return {c * std::cos(heading_rad), c * std::sin(heading_rad), -std::sin(elevation_rad)};
}

double EquirectProjection::heading(const Eigen::Vector3d& ned) {
  return std::atan2(ned.y(), ned.x());
}

double EquirectProjection::elevation(const Eigen::Vector3d& ned) {
  return std::atan2(-ned.z(), std::hypot(ned.x(), ned.y()));
}

double EquirectProjection::wrap(double rad) {
  const double w = std::fmod(rad + kPi, 2 * kPi);
  return (w < 0 ? w + 2 * kPi : w) - kPi;
}

}  // namespace scorpion::vehicle::photosphere
