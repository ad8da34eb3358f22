#include "vehicle/sim/render/DecalTexture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vehicle/sim/render/SplitMix.hpp"

namespace scorpion::vehicle::sim::render {
namespace {
// A coverage mask (CV_8U, 255 = inside) and a colour image (CV_32FC3) the size of the decal,
// plus a one-texel transparent border, turned into premultiplied texels.
void pack(const cv::Mat& mask, const cv::Mat& colour, std::vector<float>& out) {
  out.assign(static_cast<std::size_t>(mask.rows) * mask.cols * 4, 0.0f);
  for (int r = 1; r < mask.rows - 1; ++r) {
    for (int c = 1; c < mask.cols - 1; ++c) {
      const float a = mask.at<std::uint8_t>(r, c) / 255.0f;
      const cv::Vec3f& col = colour.at<cv::Vec3f>(r, c);
      float* t = &out[(static_cast<std::size_t>(r) * mask.cols + c) * 4];
      for (int k = 0; k < 3; ++k) t[k] = std::clamp(col[k], 0.0f, 1.0f) * a;
      t[3] = a;
    }
  }
}

cv::Scalar scalar(const Albedo& a) {
  return {a[0], a[1], a[2]};
}

// Local metres -> texel position, with 4 fractional bits for cv drawing.
cv::Point to_px(double x_m, double y_m, int cols, int rows) {
  const double u = x_m / DecalTexture::kTexelM + cols * 0.5 - 0.5;
  const double v = y_m / DecalTexture::kTexelM + rows * 0.5 - 0.5;
  return {static_cast<int>(std::lround(u * 16)), static_cast<int>(std::lround(v * 16))};
}

// An axis-aligned rectangle (local metres) into a coverage mask, each texel given its exact
// share of the rectangle (cv::fillPoly's anti-aliasing put edges up to half a texel off, a
// millimetre: 0.7 % of a 0.30 m marker's side). Where rectangles overlap the larger share wins.
void fill_rect(cv::Mat& img, double x0, double y0, double x1, double y1) {
  constexpr double t = DecalTexture::kTexelM;
  // Texel c spans [(c - cols / 2) t, (c + 1 - cols / 2) t] (its centre as in to_px).
  const auto share = [](double lo, double hi, double a, double b) {
    return std::clamp((std::min(hi, b) - std::max(lo, a)) / t, 0.0, 1.0);
  };
  for (int r = 0; r < img.rows; ++r) {
    const double ylo = (r - img.rows * 0.5) * t;
    const double sy = share(ylo, ylo + t, y0, y1);
    if (sy <= 0) continue;
    for (int c = 0; c < img.cols; ++c) {
      const double xlo = (c - img.cols * 0.5) * t;
      const double a = share(xlo, xlo + t, x0, x1) * sy;
      auto& px = img.at<std::uint8_t>(r, c);
      px = std::max(px, static_cast<std::uint8_t>(std::lround(a * 255)));
    }
  }
}
}  // namespace

DecalTexture::DecalTexture(double length_m, double width_m)
    : length_m_(length_m),
      width_m_(width_m),
      cols_(static_cast<int>(std::ceil(length_m / kTexelM)) + 2),
      rows_(static_cast<int>(std::ceil(width_m / kTexelM)) + 2) {}

DecalTexture DecalTexture::from_marker(const Marker& m) {
  DecalTexture d(m.size_m, m.size_m);
  const double s = m.size_m;
  cv::Mat mask = cv::Mat::zeros(d.rows_, d.cols_, CV_8U);
  cv::Mat colour(d.rows_, d.cols_, CV_32FC3, scalar(m.colour));
  switch (m.shape) {
    case MarkerShape::kSquare:
      fill_rect(mask, -s / 2, -s / 2, s / 2, s / 2);
      break;
    case MarkerShape::kCircle:
      cv::circle(mask, to_px(0, 0, d.cols_, d.rows_), static_cast<int>(s / 2 / kTexelM * 16),
                 cv::Scalar(255), cv::FILLED, cv::LINE_AA, 4);
      break;
    case MarkerShape::kT: {
      fill_rect(mask, -s / 2, -s / 2, s / 2, s / 2);
      colour.setTo(scalar(m.background));
      cv::Mat t_mask = cv::Mat::zeros(d.rows_, d.cols_, CV_8U);
      fill_rect(t_mask, 0.12 * s, -0.36 * s, 0.36 * s, 0.36 * s);   // bar
      fill_rect(t_mask, -0.38 * s, -0.10 * s, 0.13 * s, 0.10 * s);  // stem
      for (int r = 0; r < d.rows_; ++r) {
        for (int c = 0; c < d.cols_; ++c) {
          const float a = t_mask.at<std::uint8_t>(r, c) / 255.0f;
          cv::Vec3f& px = colour.at<cv::Vec3f>(r, c);
          for (int k = 0; k < 3; ++k) {
            px[k] = static_cast<float>(m.colour[k]) * a + px[k] * (1 - a);
          }
        }
      }
      break;
    }
  }
  pack(mask, colour, d.texels_);
  return d;
}

DecalTexture DecalTexture::from_panel(const CrackedPanel& p, std::uint64_t seed) {
  DecalTexture d(p.length_m, p.width_m);
  cv::Mat mask = cv::Mat::zeros(d.rows_, d.cols_, CV_8U);
  fill_rect(mask, -p.length_m / 2, -p.width_m / 2, p.length_m / 2, p.width_m / 2);
  // Concrete: aggregate speckles and a mottled surface, darker arrises along the edges.
  SplitMix rng(seed);
  cv::Mat grain(d.rows_ / 8 + 2, d.cols_ / 8 + 2, CV_32F);
  for (int r = 0; r < grain.rows; ++r) {
    for (int c = 0; c < grain.cols; ++c) grain.at<float>(r, c) = static_cast<float>(rng.uniform());
  }
  cv::resize(grain, grain, cv::Size(d.cols_, d.rows_), 0, 0, cv::INTER_CUBIC);
  cv::Mat colour(d.rows_, d.cols_, CV_32FC3);
  const double edge_m = 0.015;
  for (int r = 0; r < d.rows_; ++r) {
    for (int c = 0; c < d.cols_; ++c) {
      const double x = (c + 0.5 - d.cols_ * 0.5) * kTexelM, y = (r + 0.5 - d.rows_ * 0.5) * kTexelM;
      const double to_edge = std::min(p.length_m / 2 - std::abs(x), p.width_m / 2 - std::abs(y));
      double k = 0.85 + 0.3 * static_cast<double>(grain.at<float>(r, c));
      const double speck = rng.uniform();
      if (speck < 0.05) k *= 0.7;
      if (speck > 0.97) k *= 1.2;
      if (to_edge < edge_m) k *= 0.65 + 0.35 * std::max(0.0, to_edge) / edge_m;
      for (int m = 0; m < 3; ++m)
        colour.at<cv::Vec3f>(r, c)[m] = static_cast<float>(p.concrete[m] * k);
    }
  }
  // The cracks: dark, at their known width, drawn anti-aliased.
  cv::Mat crack_mask = cv::Mat::zeros(d.rows_, d.cols_, CV_8U);
  for (const auto& crack : p.cracks) {
    std::vector<cv::Point> line;
    for (const auto& q : crack.points_m) line.push_back(to_px(q.x(), q.y(), d.cols_, d.rows_));
    const int thickness = std::max(1, static_cast<int>(std::lround(crack.width_m / kTexelM)));
    cv::polylines(crack_mask, std::vector<std::vector<cv::Point>>{line}, false, cv::Scalar(255),
                  thickness, cv::LINE_AA, 4);
  }
  for (int r = 0; r < d.rows_; ++r) {
    for (int c = 0; c < d.cols_; ++c) {
      const float a = crack_mask.at<std::uint8_t>(r, c) / 255.0f;
      cv::Vec3f& px = colour.at<cv::Vec3f>(r, c);
      for (int k = 0; k < 3; ++k) px[k] = px[k] * (1 - 0.88f * a);
    }
  }
  pack(mask, colour, d.texels_);
  return d;
}

DecalTexture DecalTexture::from_chessboard(const Chessboard& b) {
  DecalTexture d(b.length_m(), b.width_m());
  cv::Mat mask = cv::Mat::zeros(d.rows_, d.cols_, CV_8U);
  const double l = b.length_m() / 2, w = b.width_m() / 2;
  fill_rect(mask, -l, -w, l, w);
  // Each texel's share of black, exact (the printed squares' edges are where the truth says,
  // to the precision of a float): the checker is separable, so the share is that of the
  // texel's x extent in even columns times its y extent in even rows, plus odd times odd.
  const double x0 = -b.squares_x * b.square_m / 2, y0 = -b.squares_y * b.square_m / 2;
  // Of [a, c] (metres from the squares' origin), the part in even-numbered squares, and the
  // part outside the squares (the white margin) as neither.
  auto even_share = [&](double a, double c, int squares, double& even, double& odd) {
    even = odd = 0;
    const double lo = std::max(a, 0.0), hi = std::min(c, squares * b.square_m);
    for (int i = static_cast<int>(std::floor(lo / b.square_m)); i * b.square_m < hi; ++i) {
      const double part = std::min(hi, (i + 1) * b.square_m) - std::max(lo, i * b.square_m);
      if (part > 0) (i % 2 == 0 ? even : odd) += part;
    }
    even /= (c - a);
    odd /= (c - a);
  };
  cv::Mat colour(d.rows_, d.cols_, CV_32FC3);
  for (int r = 0; r < d.rows_; ++r) {
    for (int c = 0; c < d.cols_; ++c) {
      const double xc = (c + 0.5 - d.cols_ * 0.5) * kTexelM - x0;
      const double yc = (r + 0.5 - d.rows_ * 0.5) * kTexelM - y0;
      double ex = 0, ox = 0, ey = 0, oy = 0;
      even_share(xc - kTexelM / 2, xc + kTexelM / 2, b.squares_x, ex, ox);
      even_share(yc - kTexelM / 2, yc + kTexelM / 2, b.squares_y, ey, oy);
      const auto a = static_cast<float>(ex * ey + ox * oy);
      cv::Vec3f& px = colour.at<cv::Vec3f>(r, c);
      for (int k = 0; k < 3; ++k) {
        px[k] = static_cast<float>(b.black[k]) * a + static_cast<float>(b.white[k]) * (1 - a);
      }
    }
  }
  pack(mask, colour, d.texels_);
  return d;
}

}  // namespace scorpion::vehicle::sim::render
