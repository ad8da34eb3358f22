#include "vehicle/measure/SizeRanger.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace scorpion::vehicle::measure {
namespace {
void require(bool ok, const char* field, const std::string& why) {
  if (!ok) throw std::invalid_argument(std::string("SizeRanger: ") + field + " " + why);
}

// d(range)/d(one coordinate) times one pixel, by a central difference.
template <typename F>
double derivative(const F& range_at, double& coordinate) {
  const double was = coordinate;
  coordinate = was + 0.5;
  const auto up = range_at();
  coordinate = was - 0.5;
  const auto down = range_at();
  coordinate = was;
  return up && down ? *up - *down : 0.0;
}
}  // namespace

SizeRanger::SizeRanger(const image::CameraIntrinsics& k) : SizeRanger(k, Config{}) {}

SizeRanger::SizeRanger(const image::CameraIntrinsics& k, const Config& config)
    : k_(k), config_(config) {
  require(k.fx > 0 && k.fy > 0 && k.width > 0 && k.height > 0, "camera",
          "needs a size and positive focal lengths");
  require(config.box_edge_sigma_px >= 0, "box_edge_sigma_px", "must not be negative");
  require(config.corner_sigma_px >= 0, "corner_sigma_px", "must not be negative");
  require(config.size_tolerance >= 0 && config.size_tolerance < 1, "size_tolerance",
          "must be within 0..1 (relative)");
  require(config.edge_margin_px >= 0, "edge_margin_px", "must not be negative");
}

Eigen::Vector3d SizeRanger::ray(const Eigen::Vector2d& px) const {
  return k_.ray(px.x(), px.y());
}

std::optional<double> SizeRanger::box_range(const std::array<double, 4>& box, bool horizontal,
                                            double size_m) const {
  const double xc = 0.5 * (box[0] + box[2]), yc = 0.5 * (box[1] + box[3]);
  const Eigen::Vector3d a = horizontal ? ray({box[0], yc}) : ray({xc, box[1]});
  const Eigen::Vector3d b = horizontal ? ray({box[2], yc}) : ray({xc, box[3]});
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
  if (!(angle > 1e-6)) return std::nullopt;
  return size_m / (2 * std::tan(0.5 * angle));
}

std::optional<SizeRange> SizeRanger::from_box(const std::array<double, 4>& box,
                                              double size_m) const {
  if (!(size_m > 0) || !std::isfinite(size_m)) return std::nullopt;
  for (const double v : box) {
    if (!std::isfinite(v)) return std::nullopt;
  }
  if (!(box[2] > box[0] && box[3] > box[1])) return std::nullopt;  // not x0 < x1, y0 < y1
  const double m = config_.edge_margin_px;
  const bool x_clipped = box[0] <= m || box[2] >= k_.width - 1 - m;
  const bool y_clipped = box[1] <= m || box[3] >= k_.height - 1 - m;
  const bool x_ok = !x_clipped && box[2] - box[0] >= 2;
  const bool y_ok = !y_clipped && box[3] - box[1] >= 2;
  if (!x_ok && !y_ok) return std::nullopt;
  // The larger angular extent of the two usable axes (the smaller one is the foreshortened
  // side of a plate seen at a slant).
  const auto rx = x_ok ? box_range(box, true, size_m) : std::nullopt;
  const auto ry = y_ok ? box_range(box, false, size_m) : std::nullopt;
  const bool horizontal = rx && (!ry || *rx <= *ry);
  const auto range = horizontal ? rx : ry;
  if (!range) return std::nullopt;
  std::array<double, 4> b = box;
  const auto at = [&] { return box_range(b, horizontal, size_m); };
  const double d0 = derivative(at, b[horizontal ? 0 : 1]);
  const double d1 = derivative(at, b[horizontal ? 2 : 3]);
  const double s = config_.box_edge_sigma_px;
  return finish(*range, s * s * (d0 * d0 + d1 * d1), false);
}

std::optional<double> SizeRanger::square_range(const std::array<Eigen::Vector2d, 4>& corners,
                                               double side_m) const {
  // The plate's corners in half-sides, in order around it; a plate given the other way round
  // is the mirrored square, which has the same range.
  static constexpr double kPlate[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  Eigen::Matrix<double, 8, 9> a;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = ray(corners[static_cast<std::size_t>(i)]);
    if (!(r.z() > 1e-6)) return std::nullopt;
    const double u = r.x() / r.z(), v = r.y() / r.z();
    const double x = kPlate[i][0], y = kPlate[i][1];
    a.row(2 * i) << x, y, 1, 0, 0, 0, -u * x, -u * y, -u;
    a.row(2 * i + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y, -v;
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, 8, 9>> svd(a, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 9, 1> h = svd.matrixV().col(8);
  // H = lambda [r1 side/2, r2 side/2, t]: the first two columns give the scale.
  const Eigen::Vector3d h1(h(0), h(3), h(6)), h2(h(1), h(4), h(7)), h3(h(2), h(5), h(8));
  const double scale = h1.norm() + h2.norm();
  if (!(scale > 1e-12)) return std::nullopt;
  return h3.norm() * side_m / scale;
}

std::optional<SizeRange> SizeRanger::from_square(const std::array<Eigen::Vector2d, 4>& corners,
                                                 double side_m) const {
  if (!(side_m > 0) || !std::isfinite(side_m)) return std::nullopt;
  double turn = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& p = corners[i];
    const Eigen::Vector2d& q = corners[(i + 1) % 4];
    const Eigen::Vector2d& r = corners[(i + 2) % 4];
    if (!p.allFinite() || (q - p).norm() < 4) return std::nullopt;
    const Eigen::Vector2d e1 = q - p, e2 = r - q;
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    if (i > 0 && cross * turn <= 0) return std::nullopt;  // not convex, or not in order
    turn = cross;
  }
  const auto range = square_range(corners, side_m);
  if (!range) return std::nullopt;
  std::array<Eigen::Vector2d, 4> c = corners;
  const auto at = [&] { return square_range(c, side_m); };
  double variance = 0;
  for (auto& p : c) {
    for (int axis = 0; axis < 2; ++axis) {
      const double d = derivative(at, p(axis));
      variance += d * d;
    }
  }
  const double s = config_.corner_sigma_px;
  return finish(*range, s * s * variance, true);
}

SizeRange SizeRanger::finish(double range_m, double pixel_variance_m2, bool corners) const {
  SizeRange out;
  out.range_m = range_m;
  out.pixels_m = std::sqrt(pixel_variance_m2);
  out.size_m = range_m * config_.size_tolerance;
  out.sigma_m = std::hypot(out.pixels_m, out.size_m);
  out.from_corners = corners;
  return out;
}

}  // namespace scorpion::vehicle::measure
