#include "vehicle/measure/Caliper.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::measure {
namespace {
// Normalised coordinates of a pixel, the lens undone.
Eigen::Vector2d normalised(const image::CameraIntrinsics& k, const Eigen::Vector2d& px) {
  return k.undistort({(px.x() - k.cx) / k.fx, (px.y() - k.cy) / k.fy});
}
}  // namespace

Caliper::Caliper(const image::CameraIntrinsics& k, const Segment& reference,
                 double reference_length_m, double max_tilt_deg)
    : k_(k), ref_(reference), ref_length_m_(reference_length_m) {
  if (!(reference_length_m > 0) || !std::isfinite(reference_length_m)) {
    throw std::invalid_argument("reference length " + std::to_string(reference_length_m) +
                                " m must be a positive number of metres");
  }
  if ((reference.a_px - reference.b_px).norm() < 5) {
    throw std::invalid_argument("the reference's two points are under 5 px apart: click its ends");
  }
  if (!(max_tilt_deg >= 0 && max_tilt_deg < 80)) {
    throw std::invalid_argument("max_tilt_deg " + std::to_string(max_tilt_deg) +
                                " must be within 0..80 deg");
  }
  const double t = max_tilt_deg * std::numbers::pi / 180;
  tan_tilt_ = std::tan(t);
  cos_tilt_ = std::cos(t);
  ref_span_ = (normalised(k_, ref_.a_px) - normalised(k_, ref_.b_px)).norm();
  distance_m_ = ref_length_m_ / ref_span_;
}

Eigen::Vector2d Caliper::ideal(const Eigen::Vector2d& px) const {
  return normalised(k_, px);
}

Length Caliper::measure(const Segment& t) const {
  const Eigen::Vector2d a = ideal(t.a_px), b = ideal(t.b_px);
  const double span = (a - b).norm();
  Length out;
  out.length_m = span * distance_m_;
  // Pixel sigmas to normalised ones at the points (the lens's local magnification is close to
  // 1 over the middle of the picture; fx is the scale).
  const double f = 0.5 * (k_.fx + k_.fy);
  const double target_sigma = std::hypot(t.sigma_a_px, t.sigma_b_px) / f;
  const double ref_sigma = std::hypot(ref_.sigma_a_px, ref_.sigma_b_px) / f;
  out.click_m = distance_m_ * target_sigma;
  out.scale_m = out.length_m * ref_sigma / ref_span_;
  // A tilted plane: depth changes across it with the offset between the reference's and the
  // target's middles, and a segment along the tilt is foreshortened by up to 1 - cos.
  const Eigen::Vector2d mid_t = 0.5 * (a + b), mid_r = 0.5 * (ideal(ref_.a_px) + ideal(ref_.b_px));
  out.obliquity_m = out.length_m * (tan_tilt_ * (mid_t - mid_r).norm() + (1 - cos_tilt_));
  out.sigma_m = std::sqrt(out.click_m * out.click_m + out.scale_m * out.scale_m +
                          out.obliquity_m * out.obliquity_m);
  return out;
}

double Caliper::distance_from_size(const image::CameraIntrinsics& k, const Eigen::Vector2d& a_px,
                                   const Eigen::Vector2d& b_px, double size_m) {
  const double span = (normalised(k, a_px) - normalised(k, b_px)).norm();
  return span > 0 ? size_m / span : std::numeric_limits<double>::infinity();
}

}  // namespace scorpion::vehicle::measure
