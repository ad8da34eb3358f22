#include "vehicle/measure/FrameMeasurer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace scorpion::vehicle::measure {
namespace {
std::string px(const Eigen::Vector2d& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f)", p.x(), p.y());
  return buf;
}
}  // namespace

FrameMeasurer::FrameMeasurer(const image::CameraIntrinsics& k, double max_tilt_deg,
                             double click_sigma_px)
    : k_(k),
      max_tilt_deg_(max_tilt_deg),
      click_sigma_(click_sigma_px),
      refiner_(6, click_sigma_px) {}

FrameMeasurement FrameMeasurer::measure(const cv::Mat& bgr, const PointPair& reference,
                                        double reference_length_m,
                                        const std::vector<PointPair>& targets, bool refine) const {
  if (bgr.empty()) throw std::invalid_argument("image: empty; give a picture to measure on");
  image::CameraIntrinsics k = k_;
  if (bgr.cols != k.width || bgr.rows != k.height) {
    // Same aspect ratio to within a pixel: the same camera at another resolution.
    if (std::abs(static_cast<double>(bgr.cols) * k.height / k.width - bgr.rows) > 1) {
      throw std::invalid_argument("image: " + std::to_string(bgr.cols) + "x" +
                                  std::to_string(bgr.rows) + " is not the calibration's " +
                                  std::to_string(k.width) + "x" + std::to_string(k.height) +
                                  " nor its aspect ratio; use that camera's calibration");
    }
    k = k.scaled_to(bgr.cols, bgr.rows);
  }
  if (!(reference_length_m > 0) || !std::isfinite(reference_length_m)) {
    throw std::invalid_argument("reference_length_m: must be a positive number of metres");
  }
  if (targets.empty()) {
    throw std::invalid_argument("targets: none; give at least one pair of points to measure");
  }
  const auto inside = [&](const Eigen::Vector2d& p, const std::string& field) {
    if (!(p.allFinite() && p.x() >= 0 && p.y() >= 0 && p.x() <= bgr.cols - 1 &&
          p.y() <= bgr.rows - 1)) {
      throw std::invalid_argument(field + ": point " + px(p) + " is outside the " +
                                  std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                  " picture");
    }
  };
  const auto point = [&](const Eigen::Vector2d& click) {
    MeasuredPoint m;
    m.clicked = click;
    m.refined = click;
    m.sigma_px = click_sigma_;
    if (refine) {
      const auto r = refiner_.refine(bgr, {click.x(), click.y()});
      m.refined = {r.point.x, r.point.y};
      m.kind = r.kind;
      m.sigma_px = r.sigma_px;
    }
    m.undistorted = k.undistort_pixel(m.refined.x(), m.refined.y());
    return m;
  };
  inside(reference.first, "reference");
  inside(reference.second, "reference");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    inside(targets[i].first, "targets[" + std::to_string(i) + "]");
    inside(targets[i].second, "targets[" + std::to_string(i) + "]");
  }
  FrameMeasurement out;
  out.reference_a = point(reference.first);
  out.reference_b = point(reference.second);
  out.reference_length_m = reference_length_m;
  std::unique_ptr<Caliper> caliper;
  try {
    caliper = std::make_unique<Caliper>(k,
                                        Segment{out.reference_a.refined, out.reference_b.refined,
                                                out.reference_a.sigma_px, out.reference_b.sigma_px},
                                        reference_length_m, max_tilt_deg_);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("reference: ") + e.what());
  }
  out.plane_distance_m = caliper->plane_distance_m();
  for (const auto& [a, b] : targets) {
    MeasuredLength l;
    l.a = point(a);
    l.b = point(b);
    l.length = caliper->measure(Segment{l.a.refined, l.b.refined, l.a.sigma_px, l.b.sigma_px});
    out.targets.push_back(l);
  }
  return out;
}

}  // namespace scorpion::vehicle::measure
