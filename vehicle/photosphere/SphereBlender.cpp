#include "vehicle/photosphere/SphereBlender.hpp"

#include <algorithm>

#include <opencv2/stitching/detail/blenders.hpp>

namespace scorpion::vehicle::photosphere {

std::vector<Overlap> SphereBlender::overlaps(const std::vector<WarpedFrame>& frames,
                                             const std::vector<std::pair<int, int>>& pairs,
                                             int width) {
  std::vector<Overlap> out;
  for (const auto& [i, j] : pairs) {
    const auto& a = frames[static_cast<std::size_t>(i)];
    const auto& b = frames[static_cast<std::size_t>(j)];
    if (a.bgr.empty() || b.bgr.empty()) continue;
    Overlap o;
    o.i = i;
    o.j = j;
    std::array<double, 3> si{}, sj{};
    for (const int shift : {-width, 0, width}) {
      const cv::Rect ra(a.x0, a.y0, a.bgr.cols, a.bgr.rows);
      const cv::Rect rb(b.x0 + shift, b.y0, b.bgr.cols, b.bgr.rows);
      const cv::Rect both = ra & rb;
      if (both.empty()) continue;
      for (int y = both.y; y < both.y + both.height; ++y) {
        const auto* ma = a.mask.ptr<std::uint8_t>(y - ra.y);
        const auto* mb = b.mask.ptr<std::uint8_t>(y - rb.y);
        const auto* pa = a.bgr.ptr<cv::Vec3b>(y - ra.y);
        const auto* pb = b.bgr.ptr<cv::Vec3b>(y - rb.y);
        for (int x = both.x; x < both.x + both.width; ++x) {
          if (!ma[x - ra.x] || !mb[x - rb.x]) continue;
          o.pixels += 1;
          for (int c = 0; c < 3; ++c) {
            si[static_cast<std::size_t>(c)] += pa[x - ra.x][c];
            sj[static_cast<std::size_t>(c)] += pb[x - rb.x][c];
          }
        }
      }
    }
    if (o.pixels < 1) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      o.mean_i[c] = si[c] / o.pixels;
      o.mean_j[c] = sj[c] / o.pixels;
    }
    out.push_back(o);
  }
  return out;
}

cv::Mat SphereBlender::blend(const std::vector<WarpedFrame>& frames,
                             const std::vector<std::array<double, 3>>& gains, int width) const {
  const int height = width / 2;
  cv::Mat pano = cv::Mat::zeros(height, width, CV_8UC3);
  int y_min = height, y_max = 0, margin = 0;
  for (const auto& f : frames) {
    if (f.bgr.empty()) continue;
    y_min = std::min(y_min, f.y0);
    y_max = std::max(y_max, f.y0 + f.bgr.rows);
    margin = std::max(margin, f.bgr.cols);
  }
  if (y_max <= y_min) return pano;
  margin = std::min(margin, width / 2);
  // Who owns each pixel of the band, going round: the frame that sees it farthest from its edges.
  const int rows = y_max - y_min;
  cv::Mat best(rows, width, CV_32F, cv::Scalar(-1));
  cv::Mat owner(rows, width, CV_32S, cv::Scalar(-1));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    for (int y = 0; y < f.bgr.rows; ++y) {
      const auto* sc = f.score.ptr<float>(y);
      const auto* m = f.mask.ptr<std::uint8_t>(y);
      auto* b = best.ptr<float>(f.y0 + y - y_min);
      auto* o = owner.ptr<int>(f.y0 + y - y_min);
      for (int x = 0; x < f.bgr.cols; ++x) {
        const int col = (f.x0 + x) % width;
        if (m[x] && sc[x] > b[col]) {
          b[col] = sc[x];
          o[col] = static_cast<int>(i);
        }
      }
    }
  }
  cv::detail::MultiBandBlender blender(false, bands_, CV_32F);
  const cv::Rect canvas(-margin, y_min, width + 2 * margin, rows);
  blender.prepare(canvas);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    if (f.bgr.empty()) continue;
    cv::Mat seam(f.bgr.rows, f.bgr.cols, CV_8U, cv::Scalar(0));
    for (int y = 0; y < f.bgr.rows; ++y) {
      const auto* o = owner.ptr<int>(f.y0 + y - y_min);
      auto* s = seam.ptr<std::uint8_t>(y);
      for (int x = 0; x < f.bgr.cols; ++x) {
        if (o[(f.x0 + x) % width] == static_cast<int>(i)) s[x] = 255;
      }
    }
    const auto g = i < gains.size() ? gains[i] : std::array<double, 3>{1, 1, 1};
    cv::Mat lit;
    f.bgr.convertTo(lit, CV_32FC3);
    cv::multiply(lit, cv::Scalar(g[0], g[1], g[2]), lit);
    cv::Mat img16;
    lit.convertTo(img16, CV_16SC3);
    for (const int shift : {-width, 0, width}) {
      const cv::Rect at(f.x0 + shift, f.y0, f.bgr.cols, f.bgr.rows);
      const cv::Rect in = at & canvas;
      if (in.empty()) continue;
      const cv::Rect local(in.x - at.x, in.y - at.y, in.width, in.height);
      blender.feed(img16(local), seam(local), in.tl());
    }
  }
  cv::Mat out16, out_mask;
  blender.blend(out16, out_mask);
  cv::Mat out8;
  out16.convertTo(out8, CV_8UC3);
  cv::Mat turn = out8(cv::Rect(margin, 0, width, rows));
  cv::Mat turn_mask = out_mask(cv::Rect(margin, 0, width, rows));
  turn.copyTo(pano(cv::Rect(0, y_min, width, rows)), turn_mask);
  return pano;
}

}  // namespace scorpion::vehicle::photosphere
