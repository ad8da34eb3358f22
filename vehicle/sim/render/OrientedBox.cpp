#include "vehicle/sim/render/OrientedBox.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace scorpion::vehicle::sim::render {

ScreenRect ScreenRect::clipped(double width, double height) const {
  ScreenRect r{std::clamp(x0, 0.0, width), std::clamp(y0, 0.0, height), std::clamp(x1, 0.0, width),
               std::clamp(y1, 0.0, height)};
  return r;
}

std::optional<ScreenRect> OrientedBox::project(const image::CameraIntrinsics& k,
                                               const CameraPose& cam, double near_m) const {
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    corners[static_cast<std::size_t>(i)] = cam.to_camera(centre + axes * half.cwiseProduct(s));
  }
  ScreenRect r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
               -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  bool any = false;
  auto add = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d px = *k.project(p);
    const double x = px.x(), y = px.y();
    r.x0 = std::min(r.x0, x);
    r.y0 = std::min(r.y0, y);
    r.x1 = std::max(r.x1, x);
    r.y1 = std::max(r.y1, y);
    any = true;
  };
  for (const auto& c : corners) {
    if (c.z() >= near_m) add(c);
  }
  // The 12 edges join corners that differ in one bit; where one crosses the near plane, its
  // crossing point bounds the projection too. Through a lens a straight edge bows, so its
  // inner points can bound the image as well.
  const bool lens = k.distorted();
  for (int i = 0; i < 8; ++i) {
    for (const int bit : {1, 2, 4}) {
      const int j = i | bit;
      if (j == i) continue;
      const auto& a = corners[static_cast<std::size_t>(i)];
      const auto& b = corners[static_cast<std::size_t>(j)];
      if ((a.z() < near_m) != (b.z() < near_m)) {
        const double t = (near_m - a.z()) / (b.z() - a.z());
        add(a + t * (b - a));
      }
      if (lens) {
        for (int step = 1; step < 8; ++step) {
          const Eigen::Vector3d p = a + (b - a) * (step / 8.0);
          if (p.z() >= near_m) add(p);
        }
      }
    }
  }
  if (!any) return std::nullopt;
  if (lens) {
    // Between the samples an edge bows a little further: half a pixel is plenty.
    r.x0 -= 0.5;
    r.y0 -= 0.5;
    r.x1 += 0.5;
    r.y1 += 0.5;
  }
  return r;
}

double OrientedBox::visible_fraction(const image::CameraIntrinsics& k,
                                     const CameraPose& cam) const {
  int inside = 0, total = 0;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      for (int m = 0; m < 5; ++m) {
        ++total;
        const Eigen::Vector3d s((i - 2) / 2.0, (j - 2) / 2.0, (m - 2) / 2.0);
        const Eigen::Vector3d p = cam.to_camera(centre + axes * half.cwiseProduct(s));
        if (p.z() < 0.02) continue;
        const Eigen::Vector2d px = *k.project(p);
        const double x = px.x(), y = px.y();
        if (x >= 0 && y >= 0 && x < k.width && y < k.height) ++inside;
      }
    }
  }
  return static_cast<double>(inside) / total;
}

}  // namespace scorpion::vehicle::sim::render
