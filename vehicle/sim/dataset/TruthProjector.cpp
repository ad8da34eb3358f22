#include "vehicle/sim/dataset/TruthProjector.hpp"

#include <algorithm>
#include <cmath>

namespace scorpion::vehicle::sim::dataset {

bool TruthProjector::project(double north, double east, double down, Point& out) const {
  const Eigen::Vector3d q = pose_.to_camera({north, east, down});
  if (q.z() < 0.05) return false;
  const Eigen::Vector2d px = *k_.project(q);
  out = {static_cast<float>(px.x()), static_cast<float>(px.y())};
  return true;
}

std::vector<std::vector<TruthProjector::Point>> TruthProjector::cracks(
    const render::CrackedPanel& p) const {
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  const double top = seabed_m_ - p.thickness_m;  // the decal lies on the slab's top face
  std::vector<std::vector<Point>> out;
  for (const auto& crack : p.cracks) {
    std::vector<Point> line;
    auto add = [&](const Eigen::Vector2d& m) {
      Point px{};
      if (project(p.centre_ne.x() + c * m.x() - s * m.y(), p.centre_ne.y() + s * m.x() + c * m.y(),
                  top, px)) {
        line.push_back(px);
      }
    };
    // Through the lens a straight piece of crack bows: every 2 cm keeps the projected
    // polyline on the drawn crack to well under a pixel.
    for (std::size_t i = 0; i < crack.points_m.size(); ++i) {
      if (i > 0) {
        const Eigen::Vector2d a = crack.points_m[i - 1], b = crack.points_m[i];
        const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.02)));
        for (int j = 1; j < pieces; ++j) add(a + (b - a) * (static_cast<double>(j) / pieces));
      }
      add(crack.points_m[i]);
    }
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<TruthProjector::Point> TruthProjector::keypoints(const render::Marker& m) const {
  const double c = std::cos(m.yaw_rad), s = std::sin(m.yaw_rad), h = m.size_m / 2;
  const double local[5][2] = {{0, 0}, {h, -h}, {h, h}, {-h, h}, {-h, -h}};
  std::vector<Point> out;
  for (const auto& l : local) {
    Point px{};
    if (!project(m.centre_ne.x() + c * l[0] - s * l[1], m.centre_ne.y() + s * l[0] + c * l[1],
                 seabed_m_, px)) {
      return {};
    }
    out.push_back(px);
  }
  return out;
}

}  // namespace scorpion::vehicle::sim::dataset
