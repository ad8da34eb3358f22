#include "vehicle/sim/render/ObjectOutline.hpp"

#include <cmath>
#include <numbers>

namespace scorpion::vehicle::sim::render {
namespace {
constexpr int kRing = 24;  // a 24-gon under-reaches a circle by under 1 %

// A ring of radius r about local x at local x = x (a cylinder's cross-section).
void ring_about_x(const OrientedBox& b, double x, double r, std::vector<Eigen::Vector3d>& out) {
  for (int k = 0; k < kRing; ++k) {
    const double a = 2 * std::numbers::pi * k / kRing;
    out.push_back(b.centre + b.axes * Eigen::Vector3d(x, r * std::cos(a), r * std::sin(a)));
  }
}

// A horizontal ring in the local x-y plane at local z = z.
void ring_flat(const OrientedBox& b, double r, double z, std::vector<Eigen::Vector3d>& out) {
  for (int k = 0; k < kRing; ++k) {
    const double a = 2 * std::numbers::pi * k / kRing;
    out.push_back(b.centre + b.axes * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
  }
}

// A 7 x 7 grid over the local x-y rectangle (corners included) at local z = z.
void grid_flat(const OrientedBox& b, double z, std::vector<Eigen::Vector3d>& out) {
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      out.push_back(b.centre + b.axes * Eigen::Vector3d(b.half.x() * (i - 3) / 3.0,
                                                        b.half.y() * (j - 3) / 3.0, z));
    }
  }
}
}  // namespace

void ObjectOutline::append(const SceneObject& object, const OrientedBox& b, double t_s,
                           std::vector<Eigen::Vector3d>& out) {
  if (const auto* m = std::get_if<Marker>(&object)) {
    if (m->shape == MarkerShape::kCircle) {
      for (const double f : {1.0, 0.66, 0.33}) ring_flat(b, f * m->size_m / 2, 0, out);
      out.push_back(b.centre);
    } else {
      grid_flat(b, 0, out);
    }
  } else if (std::holds_alternative<Chessboard>(object)) {
    grid_flat(b, 0, out);
  } else if (std::holds_alternative<CrackedPanel>(object)) {
    grid_flat(b, -b.half.z(), out);  // the top face (local z is down)
    grid_flat(b, b.half.z(), out);   // and its footprint on the seabed
  } else if (const auto* p = std::get_if<Pipe>(&object)) {
    for (int i = 0; i <= 4; ++i)
      ring_about_x(b, b.half.x() * (i - 2) / 2.0, p->outer_diameter_m / 2, out);
  } else if (const auto* bo = std::get_if<Bottle>(&object)) {
    const double l = bo->length_m, r = bo->diameter_m / 2;
    // The body (three rings), the shoulder and the neck, as SyntheticCamera builds them.
    for (const double x : {-l / 2, 0.0, l / 2 - 0.32 * l}) ring_about_x(b, x, r, out);
    ring_about_x(b, l / 2 - 0.22 * l, 0.62 * r, out);
    ring_about_x(b, l / 2, 0.34 * r, out);
  } else if (const auto* j = std::get_if<Jellyfish>(&object)) {
    const JellyfishState s = JellyfishState::at(*j, t_s);
    const double r = s.bell_radius_m, h = s.bell_height_m, arms = s.arms_length_m();
    OrientedBox rim = b;
    rim.centre = s.rim_centre_ned;
    // Bell rings from the margin up to the crown, the fringe's and the arms' lower ends.
    for (const double f : {0.0, 0.5, 0.85}) ring_flat(rim, r * std::sqrt(1 - f * f), -f * h, out);
    out.push_back(rim.centre + Eigen::Vector3d(0, 0, -h));
    ring_flat(rim, 0.96 * r, 0.55 * arms, out);
    ring_flat(rim, 0.22 * r, arms, out);
  }
}

}  // namespace scorpion::vehicle::sim::render
