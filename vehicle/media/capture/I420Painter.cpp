#include "vehicle/media/capture/I420Painter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::media::capture {

std::array<unsigned char, 3> I420Painter::class_rgb(const std::string& cls) {
  if (cls == "jellyfish") return {255, 64, 255};
  if (cls == "bottle") return {64, 255, 64};
  if (cls.rfind("marker", 0) == 0) return {255, 64, 64};
  if (cls == "cracked_panel") return {255, 200, 0};
  if (cls == "pipe") return {64, 200, 255};
  if (cls == "ball") return {255, 160, 0};  // the test camera's detector
  return {255, 255, 255};
}

std::string I420Painter::label(const image::Detection& d) {
  if (!(d.distance_m > 0)) return d.cls;
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.1f m", static_cast<double>(d.distance_m));
  return d.cls + buf;
}

void I420Painter::draw(const image::I420View& img,
                       const std::vector<image::Detection>& detections) {
  cv::Mat y(img.height, img.width, CV_8UC1, img.y, static_cast<std::size_t>(img.stride_y));
  cv::Mat u(img.height / 2, img.width / 2, CV_8UC1, img.u, static_cast<std::size_t>(img.stride_u));
  cv::Mat v(img.height / 2, img.width / 2, CV_8UC1, img.v, static_cast<std::size_t>(img.stride_v));
  for (const auto& d : detections) {
    const auto [r, g, b] = class_rgb(d.cls);
    // BT.601 limited range, as jpegenc and the browsers assume for I420.
    const double yy = 16 + 0.257 * r + 0.504 * g + 0.098 * b;
    const double uu = 128 - 0.148 * r - 0.291 * g + 0.439 * b;
    const double vv = 128 + 0.439 * r - 0.368 * g - 0.071 * b;
    auto clampx = [&](float x) {
      return std::clamp(static_cast<int>(std::lround(x)), 0, img.width - 1);
    };
    auto clampy = [&](float x) {
      return std::clamp(static_cast<int>(std::lround(x)), 0, img.height - 1);
    };
    const cv::Point p0(clampx(d.bbox_px[0]), clampy(d.bbox_px[1]));
    const cv::Point p1(clampx(d.bbox_px[2]), clampy(d.bbox_px[3]));
    cv::rectangle(y, p0, p1, cv::Scalar(yy), 2);
    cv::rectangle(u, p0 / 2, p1 / 2, cv::Scalar(uu), 1);
    cv::rectangle(v, p0 / 2, p1 / 2, cv::Scalar(vv), 1);
    const cv::Point label(p0.x + 2, std::max(12, p0.y - 4));
    cv::putText(y, I420Painter::label(d), label, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(yy), 1,
                cv::LINE_AA);
  }
}

}  // namespace scorpion::vehicle::media::capture
