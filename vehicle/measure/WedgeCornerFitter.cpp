#include "vehicle/measure/WedgeCornerFitter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::measure {
namespace {

constexpr double kCircleRadiusPx = 5;
constexpr int kAngles = 144;
constexpr double kProfileHalfPx = 6;
constexpr double kProfileStepPx = 0.5;
constexpr double kMinContrast = 10;  // grey levels between an edge's two sides
constexpr double kFloorPx = 0.04;    // what the lines' residuals do not show (pixel sampling)

// Bilinear sample of a float patch; false outside it.
bool sample(const cv::Mat& f, cv::Point2d p, double& v) {
  if (!(p.x >= 0 && p.y >= 0 && p.x < f.cols - 1 && p.y < f.rows - 1)) return false;
  const int ix = static_cast<int>(p.x), iy = static_cast<int>(p.y);
  const double ax = p.x - ix, ay = p.y - iy;
  const auto at = [&](int r, int c) { return static_cast<double>(f.at<float>(r, c)); };
  v = (1 - ax) * (1 - ay) * at(iy, ix) + ax * (1 - ay) * at(iy, ix + 1) +
      (1 - ax) * ay * at(iy + 1, ix) + ax * ay * at(iy + 1, ix + 1);
  return true;
}

struct Line {
  cv::Point2d centre, dir;  // dir points away from the corner
  double perpendicular_sigma_at_corner = 0;
};

// The two edge directions leaving p: the strongest rise and the strongest fall of the intensity
// around a circle. Empty when another rise or fall nearly as strong is there too (a saddle or
// clutter) or the contrast is too low.
bool edge_directions(const cv::Mat& f, cv::Point2d p, std::array<cv::Point2d, 2>& dirs) {
  std::array<double, kAngles> ring{};
  for (int i = 0; i < kAngles; ++i) {
    const double a = 2 * std::numbers::pi * i / kAngles;
    if (!sample(f, p + kCircleRadiusPx * cv::Point2d(std::cos(a), std::sin(a)),
                ring[static_cast<std::size_t>(i)])) {
      return false;
    }
  }
  const auto at = [&ring](int i) {
    return ring[static_cast<std::size_t>((i + kAngles) % kAngles)];
  };
  std::array<double, kAngles> d{};
  for (int i = 0; i < kAngles; ++i) {
    d[static_cast<std::size_t>(i)] =
        (at(i + 2) + 2 * at(i + 1) - 2 * at(i - 1) - at(i - 2)) / 4;  // smoothed derivative
  }
  const auto rise = static_cast<int>(std::max_element(d.begin(), d.end()) - d.begin());
  const auto fall = static_cast<int>(std::min_element(d.begin(), d.end()) - d.begin());
  const double up = d[static_cast<std::size_t>(rise)], down = -d[static_cast<std::size_t>(fall)];
  if (std::min(up, down) < kMinContrast / 4) return false;
  // A second rise (or fall) well away from the first and over half as strong: not one wedge.
  const auto apart = [](int i, int j) {
    const int g = std::abs(i - j) % kAngles;
    return std::min(g, kAngles - g) > kAngles / 12;
  };
  for (int i = 0; i < kAngles; ++i) {
    const double v = d[static_cast<std::size_t>(i)];
    if ((v > 0.5 * up && apart(i, rise)) || (-v > 0.5 * down && apart(i, fall))) return false;
  }
  for (int k = 0; k < 2; ++k) {
    const double a = 2 * std::numbers::pi * (k == 0 ? rise : fall) / kAngles;
    dirs[static_cast<std::size_t>(k)] = {std::cos(a), std::sin(a)};
  }
  return true;
}

// Points on the edge leaving p along dir: in each profile across it, where the intensity is
// half-way between its two sides. Then a line through them, outliers dropped.
bool fit_edge(const cv::Mat& f, cv::Point2d p, cv::Point2d dir, double reach, Line& out) {
  const cv::Point2d n(-dir.y, dir.x);
  std::vector<cv::Point2d> pts;
  constexpr int kSamples = static_cast<int>(2 * kProfileHalfPx / kProfileStepPx) + 1;
  std::array<double, kSamples> prof{};
  int sign = 0;
  for (double t = 4; t <= reach; t += 1) {
    const cv::Point2d q = p + t * dir;
    bool inside = true;
    for (int i = 0; i < kSamples && inside; ++i) {
      inside = sample(f, q + (-kProfileHalfPx + i * kProfileStepPx) * n,
                      prof[static_cast<std::size_t>(i)]);
    }
    if (!inside) break;
    // The two sides' levels close to the edge (3 +- 0.5 px either side of the profile's
    // middle): the ground's texture further out would move the half-way level.
    const auto level = [&prof](int from) {
      const auto i = static_cast<std::size_t>(from);
      return (prof[i] + prof[i + 1] + prof[i + 2]) / 3;
    };
    const double lo = level(kSamples / 2 - 7), hi = level(kSamples / 2 + 5);
    const double contrast = hi - lo;
    if (std::abs(contrast) < kMinContrast) continue;
    const int s = contrast > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) continue;
    const double mid = (lo + hi) / 2;
    // The crossing of the mid level nearest the profile's middle.
    double best = 1e9;
    for (int i = 0; i + 1 < kSamples; ++i) {
      const auto at = static_cast<std::size_t>(i);
      const double a = prof[at] - mid;
      const double b = prof[at + 1] - mid;
      if ((a <= 0) == (b <= 0) || a == b) continue;
      const double cross = -kProfileHalfPx + (i + a / (a - b)) * kProfileStepPx;
      if (std::abs(cross) < std::abs(best)) best = cross;
    }
    if (std::abs(best) <= 2) pts.push_back(q + best * n);
  }
  // A line by total least squares, refitted without the points more than 0.5 px (or three
  // times the residual's spread) off it.
  for (int pass = 0; pass < 3; ++pass) {
    if (pts.size() < 6) return false;
    cv::Point2d c(0, 0);
    for (const auto& q : pts) c += q;
    c *= 1.0 / static_cast<double>(pts.size());
    double sxx = 0, syy = 0, sxy = 0;
    for (const auto& q : pts) {
      sxx += (q.x - c.x) * (q.x - c.x);
      syy += (q.y - c.y) * (q.y - c.y);
      sxy += (q.x - c.x) * (q.y - c.y);
    }
    const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
    cv::Point2d d(std::cos(theta), std::sin(theta));
    if (d.dot(c - p) < 0) d = -d;
    const cv::Point2d nn(-d.y, d.x);
    double ss = 0, st = 0, st2 = 0;
    for (const auto& q : pts) {
      const double r = (q - c).dot(nn), t = (q - c).dot(d);
      ss += r * r;
      st += t;
      st2 += t * t;
    }
    const auto count = static_cast<double>(pts.size());
    const double rms = std::sqrt(ss / std::max(1.0, count - 2));
    const double spread = std::max(1e-6, st2 - st * st / count);
    out.centre = c;
    out.dir = d;
    const double to_corner = (p - c).dot(d);
    out.perpendicular_sigma_at_corner =
        std::sqrt(rms * rms / count + to_corner * to_corner * rms * rms / spread);
    const double limit = std::max(0.15, std::min(0.5, 3 * rms));
    const auto far = [&](const cv::Point2d& q) { return std::abs((q - c).dot(nn)) > limit; };
    const std::size_t before = pts.size();
    std::erase_if(pts, far);
    if (pts.size() == before) return true;
  }
  return pts.size() >= 6;
}

}  // namespace

std::optional<WedgeCornerFitter::Corner> WedgeCornerFitter::fit(const cv::Mat& grey,
                                                                cv::Point2d start,
                                                                double max_move_px) const {
  const int half = static_cast<int>(std::ceil(reach_ + kProfileHalfPx + max_move_px)) + 2;
  const cv::Rect win(static_cast<int>(std::floor(start.x)) - half,
                     static_cast<int>(std::floor(start.y)) - half, 2 * half + 1, 2 * half + 1);
  if (grey.empty() || grey.type() != CV_8UC1 ||
      (win & cv::Rect(0, 0, grey.cols, grey.rows)) != win) {
    return std::nullopt;
  }
  cv::Mat f;
  grey(win).convertTo(f, CV_32F);
  const cv::Point2d origin(win.x, win.y);
  cv::Point2d p = start - origin;
  std::array<cv::Point2d, 2> dirs;
  if (!edge_directions(f, p, dirs)) return std::nullopt;
  Corner out;
  for (int iter = 0; iter < 4; ++iter) {
    std::array<Line, 2> lines;
    for (std::size_t k = 0; k < 2; ++k) {
      if (!fit_edge(f, p, dirs[k], reach_, lines[k])) return std::nullopt;
    }
    const double sin_a = lines[0].dir.x * lines[1].dir.y - lines[0].dir.y * lines[1].dir.x;
    if (std::abs(sin_a) < std::sin(25 * std::numbers::pi / 180)) return std::nullopt;
    // centre0 + u dir0 = centre1 + v dir1.
    const cv::Point2d w = lines[1].centre - lines[0].centre;
    const double u = (w.x * lines[1].dir.y - w.y * lines[1].dir.x) / sin_a;
    const cv::Point2d next = lines[0].centre + u * lines[0].dir;
    if (std::hypot(next.x + origin.x - start.x, next.y + origin.y - start.y) > max_move_px) {
      return std::nullopt;
    }
    const double moved = std::hypot(next.x - p.x, next.y - p.y);
    p = next;
    dirs = {lines[0].dir, lines[1].dir};
    out.point = p + origin;
    out.sigma_px = std::sqrt(std::pow(lines[0].perpendicular_sigma_at_corner, 2) +
                             std::pow(lines[1].perpendicular_sigma_at_corner, 2)) /
                       std::abs(sin_a) +
                   kFloorPx;
    out.angle_deg =
        std::acos(std::clamp(lines[0].dir.dot(lines[1].dir), -1.0, 1.0)) * 180 / std::numbers::pi;
    if (moved < 0.01) break;
  }
  return out;
}

}  // namespace scorpion::vehicle::measure
