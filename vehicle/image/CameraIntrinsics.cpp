#include "vehicle/image/CameraIntrinsics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::image {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// d(r_distorted)/d(r) of the radial part at r^2: where it is no longer clearly positive the
// polynomial folds back and no longer describes the lens.
double radial_slope(const std::array<double, 5>& d, double r2) {
  return 1 + 3 * d[0] * r2 + 5 * d[1] * r2 * r2 + 7 * d[4] * r2 * r2 * r2;
}
constexpr double kMinSlope = 0.05;
}  // namespace

CameraIntrinsics CameraIntrinsics::from_fov(int width, int height, double hfov_deg,
                                            const std::array<double, 5>& distortion) {
  if (width < 16 || width > 8192 || height < 16 || height > 8192) {
    throw std::invalid_argument("camera size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 16..8192 px per side");
  }
  if (!(hfov_deg > 1 && hfov_deg < 179)) {
    throw std::invalid_argument("camera field of view " + std::to_string(hfov_deg) +
                                " deg is outside (1, 179) deg; a fisheye needs its own model");
  }
  for (const double c : distortion) {
    if (!std::isfinite(c) || std::abs(c) > 10) {
      throw std::invalid_argument("camera distortion coefficient " + std::to_string(c) +
                                  " is not a finite number within +-10");
    }
  }
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.distortion = distortion;
  const double edge = std::tan(hfov_deg * kDeg / 2);
  if (radial_slope(distortion, edge * edge) < kMinSlope) {
    throw std::invalid_argument("camera distortion folds back inside the " +
                                std::to_string(hfov_deg) +
                                " deg field of view: make k1 less negative or the field narrower");
  }
  k.cx = width / 2.0;
  k.cy = height / 2.0;
  // The focal length that puts the rays of the image's left and right edges hfov_deg apart
  // through the lens: the radial part alone as the first guess, then bisection (the
  // decentring terms make the two sides differ a little).
  const double guess = (width / 2.0) / k.distort({edge, 0}).x();
  double lo = guess * 0.8, hi = guess * 1.25;
  for (int it = 0; it < 80; ++it) {
    k.fx = k.fy = 0.5 * (lo + hi);
    (k.hfov_deg() > hfov_deg ? lo : hi) = k.fx;
  }
  k.fx = k.fy = 0.5 * (lo + hi);
  return k;
}

bool CameraIntrinsics::distorted() const {
  for (const double c : distortion) {
    if (c != 0) return true;
  }
  return false;
}

double CameraIntrinsics::hfov_deg() const {
  const Eigen::Vector3d l = ray(0, cy), r = ray(width, cy);
  return (std::atan2(-l.x(), l.z()) + std::atan2(r.x(), r.z())) / kDeg;
}

double CameraIntrinsics::vfov_deg() const {
  const Eigen::Vector3d t = ray(cx, 0), b = ray(cx, height);
  return (std::atan2(-t.y(), t.z()) + std::atan2(b.y(), b.z())) / kDeg;
}

CameraIntrinsics CameraIntrinsics::scaled_to(int new_width, int new_height) const {
  if (new_width < 16 || new_width > 8192 || new_height < 16 || new_height > 8192) {
    throw std::invalid_argument("camera size " + std::to_string(new_width) + "x" +
                                std::to_string(new_height) + " is outside 16..8192 px per side");
  }
  CameraIntrinsics k = *this;
  const double s = static_cast<double>(new_width) / width;
  k.width = new_width;
  k.height = new_height;
  k.fx = fx * s;
  k.fy = fy * s;
  k.cx = cx * s;
  k.cy = cy * static_cast<double>(new_height) / height;
  return k;
}

Eigen::Vector2d CameraIntrinsics::distort(const Eigen::Vector2d& p) const {
  const auto& [k1, k2, p1, p2, k3] = distortion;
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

Eigen::Vector2d CameraIntrinsics::undistort(const Eigen::Vector2d& d) const {
  if (!distorted()) return d;
  const auto& [k1, k2, p1, p2, k3] = distortion;
  Eigen::Vector2d p = d;
  for (int it = 0; it < 20; ++it) {
    const double x = p.x(), y = p.y(), r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial = k1 + r2 * (2 * k2 + 3 * k3 * r2);  // d radial / d r2
    const Eigen::Vector2d f = distort(p) - d;
    Eigen::Matrix2d j;
    j(0, 0) = radial + 2 * x * x * dradial + 2 * p1 * y + 6 * p2 * x;
    j(0, 1) = 2 * x * y * dradial + 2 * p1 * x + 2 * p2 * y;
    j(1, 0) = 2 * x * y * dradial + 2 * p1 * x + 2 * p2 * y;
    j(1, 1) = radial + 2 * y * y * dradial + 6 * p1 * y + 2 * p2 * x;
    const double det = j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
    if (std::abs(det) < 1e-12) break;
    const Eigen::Vector2d step((j(1, 1) * f.x() - j(0, 1) * f.y()) / det,
                               (j(0, 0) * f.y() - j(1, 0) * f.x()) / det);
    p -= step;
    if (step.squaredNorm() < 1e-24) break;
  }
  return p;
}

std::optional<Eigen::Vector2d> CameraIntrinsics::project(const Eigen::Vector3d& p) const {
  if (p.z() <= 1e-9) return std::nullopt;
  Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  if (distorted()) {
    if (radial_slope(distortion, n.squaredNorm()) < kMinSlope) {
      // Beyond the lens model: somewhere well outside the image, in the point's direction.
      const double far = 10.0 * (width + height);
      const Eigen::Vector2d dir = n.normalized();
      return Eigen::Vector2d(cx + far * dir.x(), cy + far * dir.y());
    }
    n = distort(n);
  }
  return Eigen::Vector2d(fx * n.x() + cx, fy * n.y() + cy);
}

Eigen::Vector3d CameraIntrinsics::ray(double u, double v) const {
  const Eigen::Vector2d n = undistort({(u - cx) / fx, (v - cy) / fy});
  return Eigen::Vector3d(n.x(), n.y(), 1.0).normalized();
}

Eigen::Vector2d CameraIntrinsics::undistort_pixel(double u, double v) const {
  const Eigen::Vector2d n = undistort({(u - cx) / fx, (v - cy) / fy});
  return {fx * n.x() + cx, fy * n.y() + cy};
}

}  // namespace scorpion::vehicle::image
