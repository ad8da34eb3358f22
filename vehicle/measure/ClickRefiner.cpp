#include "vehicle/measure/ClickRefiner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::measure {
namespace {
// Bilinear sample of a float image (clamped to its border).
double sample(const cv::Mat& f, double x, double y) {
  x = std::clamp(x, 0.0, f.cols - 1.001);
  y = std::clamp(y, 0.0, f.rows - 1.001);
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  const double ax = x - ix, ay = y - iy;
  const auto at = [&](int r, int c) { return static_cast<double>(f.at<float>(r, c)); };
  return (1 - ax) * (1 - ay) * at(iy, ix) + ax * (1 - ay) * at(iy, ix + 1) +
         (1 - ax) * ay * at(iy + 1, ix) + ax * ay * at(iy + 1, ix + 1);
}

// The image as one channel whose contrast around the click is the colours' own: the BGR
// values of the neighbourhood projected on their main axis of variation, spread over 0..255.
// A coloured marker on a ground of the same brightness (teal on green gravel) has little
// contrast in luminance and much along that axis. Outside the neighbourhood, luminance.
// The neighbourhood is a 33 px square: larger, it takes in other colours than the two the
// click sits between (a T's stem beside its plate's corner) and loses their axis.
cv::Mat contrast_channel(const cv::Mat& bgr, cv::Point2d click) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  constexpr int kHalf = 16;
  const cv::Rect win = cv::Rect(static_cast<int>(click.x) - kHalf,
                                static_cast<int>(click.y) - kHalf, 2 * kHalf + 1, 2 * kHalf + 1) &
                       cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (win.area() < 25) return grey;
  cv::Mat samples;
  bgr(win).clone().reshape(1, win.area()).convertTo(samples, CV_64F);
  cv::Mat covar, mean;
  cv::calcCovarMatrix(samples, covar, mean, cv::COVAR_NORMAL | cv::COVAR_ROWS | cv::COVAR_SCALE);
  cv::Mat values, vectors;
  cv::eigen(covar, values, vectors);
  const double spread = std::sqrt(std::max(values.at<double>(0), 0.0));
  if (spread < 1.0) return grey;  // flat: luminance is as good
  const double gain = 127.0 / (3 * spread);
  for (int y = win.y; y < win.y + win.height; ++y) {
    for (int x = win.x; x < win.x + win.width; ++x) {
      const cv::Vec3b& c = bgr.at<cv::Vec3b>(y, x);
      double p = 0;
      for (int k = 0; k < 3; ++k) {
        p += vectors.at<double>(0, k) * (c[k] - mean.at<double>(0, k));
      }
      grey.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(128 + gain * p);
    }
  }
  return grey;
}
}  // namespace

ClickRefiner::Refined ClickRefiner::refine(const cv::Mat& image, cv::Point2d click) const {
  Refined out;
  out.point = click;
  out.sigma_px = click_sigma_;
  if (image.empty() ||
      !(click.x >= 0 && click.y >= 0 && click.x < image.cols && click.y < image.rows)) {
    return out;
  }
  // Near the border the window shrinks to fit (down to 3 px each side).
  const int room = static_cast<int>(std::min(
                       {click.x, click.y, image.cols - 1 - click.x, image.rows - 1 - click.y})) -
                   3;
  const int r = std::min(radius_, room);
  if (r < 3) return out;
  cv::Mat grey;
  if (image.channels() == 3) {
    grey = contrast_channel(image, click);
  } else {
    grey = image;
  }
  const cv::Rect win(static_cast<int>(click.x) - r - 2, static_cast<int>(click.y) - r - 2,
                     2 * r + 5, 2 * r + 5);
  cv::Mat patch;
  grey(win).convertTo(patch, CV_32F);
  cv::Mat gx, gy;
  cv::Sobel(patch, gx, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(patch, gy, CV_32F, 0, 1, 3, 1.0 / 8);
  // The structure tensor over the window: two large eigenvalues = a corner, one = an edge.
  double sxx = 0, syy = 0, sxy = 0;
  for (int y = 2; y < patch.rows - 2; ++y) {
    for (int x = 2; x < patch.cols - 2; ++x) {
      const double a = gx.at<float>(y, x), b = gy.at<float>(y, x);
      sxx += a * a;
      syy += b * b;
      sxy += a * b;
    }
  }
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
  const double l1 = tr / 2 + disc, l2 = tr / 2 - disc;
  const double n = (patch.rows - 4.0) * (patch.cols - 4.0);
  // Contrast under about 2 grey levels per pixel of gradient across the window: nothing to
  // refine on.
  if (l1 / n < 4.0) return out;
  if (l2 > 0.15 * l1) {
    std::vector<cv::Point2f> pts{
        cv::Point2f(static_cast<float>(click.x), static_cast<float>(click.y))};
    // A wide window first to reach the corner from a click a few pixels off, then a narrow
    // one from there: the wide window's view of the ground around a small object biases it.
    const cv::TermCriteria stop(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 1e-3);
    cv::cornerSubPix(grey, pts, cv::Size(r, r), cv::Size(-1, -1), stop);
    const int narrow = std::max(3, r / 2);
    if (pts[0].x >= narrow + 2 && pts[0].y >= narrow + 2 && pts[0].x < grey.cols - narrow - 3 &&
        pts[0].y < grey.rows - narrow - 3) {
      cv::cornerSubPix(grey, pts, cv::Size(narrow, narrow), cv::Size(-1, -1), stop);
    }
    cv::Point2d p(pts[0].x, pts[0].y);
    const bool found = std::hypot(p.x - click.x, p.y - click.y) <= r;
    if (!found) p = click;
    // The corner of one straight-edged wedge (a marker's, a plate's): its edges' lines meet
    // more precisely than cornerSubPix's, whose window sees the ground's texture too.
    if (const auto wedge = wedge_.fit(grey, p, 3.0);
        wedge && std::hypot(wedge->point.x - click.x, wedge->point.y - click.y) <= r) {
      out.point = wedge->point;
      out.kind = Kind::kCorner;
      out.sigma_px = wedge->sigma_px;
    } else if (found) {
      out.point = p;
      out.kind = Kind::kCorner;
      out.sigma_px = 0.25;
    }
    return out;
  }
  // An edge: its normal is the tensor's main eigenvector; sample the gradient magnitude along
  // it through the click, take the peak and interpolate it.
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const double nx = std::cos(theta), ny = std::sin(theta);
  cv::Mat mag;
  cv::magnitude(gx, gy, mag);
  const double cx = click.x - win.x, cy = click.y - win.y;
  int best = 0;
  double best_v = -1;
  std::vector<double> along(static_cast<std::size_t>(2 * r + 1));
  for (int s = -r; s <= r; ++s) {
    const double v = sample(mag, cx + s * nx, cy + s * ny);
    const int k = s + r;
    along[static_cast<std::size_t>(k)] = v;
    if (v > best_v) {
      best_v = v;
      best = s;
    }
  }
  double offset = best;
  if (best > -r && best < r) {
    // The samples either side of the peak; |best| < r, so the indices are in range.
    const auto at = [&along](int k) { return along[static_cast<std::size_t>(k)]; };
    const double a = at(best + r - 1);
    const double b = at(best + r);
    const double c = at(best + r + 1);
    const double denom = a - 2 * b + c;
    if (denom < 0) offset += 0.5 * (a - c) / denom;
  }
  out.point = {click.x + offset * nx, click.y + offset * ny};
  out.kind = Kind::kEdge;
  // Across the edge a few tenths of a pixel; along it the click's own: the larger counts for
  // a length in an unknown direction.
  out.sigma_px = click_sigma_;
  return out;
}

}  // namespace scorpion::vehicle::measure
