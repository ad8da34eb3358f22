#include "vehicle/photosphere/SphereWarper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::photosphere {

namespace {

bool inside(const std::optional<Eigen::Vector2d>& px, const image::CameraIntrinsics& k) {
  return px && px->x() >= 0 && px->y() >= 0 && px->x() <= k.width - 1 && px->y() <= k.height - 1;
}

}  // namespace

WarpedFrame SphereWarper::warp(const cv::Mat& bgr, const image::CameraIntrinsics& k,
                               const Eigen::Matrix3d& r_world_cam) const {
  WarpedFrame out;
  const auto& p = projection_;
  const Eigen::Matrix3d r_cam_world = r_world_cam.transpose();
  const double centre = EquirectProjection::heading(r_world_cam * k.ray(k.cx, k.cy));
  // The footprint from the frame's border, headings unwrapped around the centre's.
  double h_min = std::numeric_limits<double>::max(), h_max = -h_min;
  double e_min = h_min, e_max = -h_min;
  constexpr int kSteps = 48;
  for (int s = 0; s <= kSteps; ++s) {
    const double t = static_cast<double>(s) / kSteps;
    const double us[4] = {t * (k.width - 1), t * (k.width - 1), 0, k.width - 1.0};
    const double vs[4] = {0, k.height - 1.0, t * (k.height - 1), t * (k.height - 1)};
    for (int e = 0; e < 4; ++e) {
      const Eigen::Vector3d d = r_world_cam * k.ray(us[e], vs[e]);
      const double h = centre + EquirectProjection::wrap(EquirectProjection::heading(d) - centre);
      const double el = EquirectProjection::elevation(d);
      h_min = std::min(h_min, h);
      h_max = std::max(h_max, h);
      e_min = std::min(e_min, el);
      e_max = std::max(e_max, el);
    }
  }
  // A pole in view: every heading, up to that pole.
  constexpr double kPole = 1.5707963267948966;
  if (inside(k.project(r_cam_world * Eigen::Vector3d(0, 0, -1)), k)) {
    e_max = kPole;
    h_min = centre - 3.141592653589793;
    h_max = centre + 3.141592653589793;
  }
  if (inside(k.project(r_cam_world * Eigen::Vector3d(0, 0, 1)), k)) {
    e_min = -kPole;
    h_min = centre - 3.141592653589793;
    h_max = centre + 3.141592653589793;
  }
  const int x_first = static_cast<int>(std::floor(p.col_of(h_min))) - 1;
  const int x_last =
      std::min(static_cast<int>(std::ceil(p.col_of(h_max))) + 1, x_first + p.width() - 1);
  const int y_first = std::max(0, static_cast<int>(std::floor(p.row_of(e_max))) - 1);
  const int y_last = std::min(p.height() - 1, static_cast<int>(std::ceil(p.row_of(e_min))) + 1);
  if (x_last < x_first || y_last < y_first) return out;
  const int w = x_last - x_first + 1, h = y_last - y_first + 1;
  cv::Mat map_x(h, w, CV_32F), map_y(h, w, CV_32F);
  out.mask = cv::Mat::zeros(h, w, CV_8U);
  out.score = cv::Mat::zeros(h, w, CV_32F);
  for (int y = 0; y < h; ++y) {
    const double el = p.elevation_of(y_first + y);
    auto* mx = map_x.ptr<float>(y);
    auto* my = map_y.ptr<float>(y);
    auto* m = out.mask.ptr<std::uint8_t>(y);
    auto* sc = out.score.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d d = EquirectProjection::direction(p.heading_of(x_first + x), el);
      const auto px = k.project(r_cam_world * d);
      mx[x] = -1;
      my[x] = -1;
      if (!inside(px, k)) continue;
      mx[x] = static_cast<float>(px->x());
      my[x] = static_cast<float>(px->y());
      m[x] = 255;
      const double fu = 1 - std::abs(2 * px->x() / (k.width - 1) - 1);
      const double fv = 1 - std::abs(2 * px->y() / (k.height - 1) - 1);
      sc[x] = static_cast<float>(fu * fv);
    }
  }
  cv::remap(bgr, out.bgr, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  out.x0 = ((x_first % p.width()) + p.width()) % p.width();
  out.y0 = y_first;
  return out;
}

}  // namespace scorpion::vehicle::photosphere
