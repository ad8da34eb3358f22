#include "vehicle/measure/WedgeCornerFitter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

namespace scorpion::vehicle::measure {
namespace {

// A light square turned by yaw about its corner (x0, y0) on a textured darker ground, each
// pixel (centre at integer coordinates) shaded by its share of the square from 8 x 8 samples.
cv::Mat turned_square(double x0, double y0, double side, double yaw, std::uint32_t seed) {
  cv::Mat img(160, 200, CV_8UC1);
  std::mt19937 rng(seed);
  std::normal_distribution<double> grain(0, 6);
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (int r = 0; r < img.rows; ++r) {
    for (int col = 0; col < img.cols; ++col) {
      int in = 0;
      for (int i = 0; i < 8; ++i) {
        for (int j = 0; j < 8; ++j) {
          const double x = col - 0.5 + (i + 0.5) / 8 - x0, y = r - 0.5 + (j + 0.5) / 8 - y0;
          const double u = c * x + s * y, v = -s * x + c * y;
          in += (u >= 0 && u <= side && v >= 0 && v <= side) ? 1 : 0;
        }
      }
      const double ground = 70 + 12 * std::sin(col * 0.7) * std::cos(r * 0.45) + grain(rng);
      const double a = in / 64.0;
      img.at<std::uint8_t>(r, col) =
          static_cast<std::uint8_t>(std::clamp(std::lround(ground * (1 - a) + 190 * a), 0L, 255L));
    }
  }
  return img;
}

// The corner of a marker-like wedge on textured ground is found to under a quarter of a pixel (the
// ground's strong texture is the limit) from a start a pixel or two off, whatever the wedge's turn.
TEST(WedgeCornerFitter, FindsAWedgesCornerOnTexturedGround) {
  const WedgeCornerFitter fitter;
  double worst = 0;
  for (int k = 0; k < 12; ++k) {
    const double yaw = 0.13 + 0.5 * k, x0 = 100.3 + 0.07 * k, y0 = 80.6 - 0.05 * k;
    const cv::Mat img = turned_square(x0, y0, 40, yaw, static_cast<std::uint32_t>(k + 1));
    const auto got = fitter.fit(img, {x0 + 1.2, y0 - 0.9}, 4);
    ASSERT_TRUE(got.has_value()) << "yaw " << yaw;
    const double err = std::hypot(got->point.x - x0, got->point.y - y0);
    worst = std::max(worst, err);
    EXPECT_LT(err, 0.25) << "yaw " << yaw << ": " << got->point << " vs " << x0 << ", " << y0;
    EXPECT_NEAR(got->angle_deg, 90, 2);
    EXPECT_LT(got->sigma_px, 0.2);
  }
  std::printf("wedge corner: worst %.3f px over 12 turns\n", worst);
}

// A saddle (a chessboard's corner) and a flat patch are not a wedge.
TEST(WedgeCornerFitter, RefusesASaddleAndAFlatPatch) {
  cv::Mat saddle(100, 100, CV_8UC1);
  for (int r = 0; r < 100; ++r) {
    for (int c = 0; c < 100; ++c) {
      saddle.at<std::uint8_t>(r, c) = ((r < 50) == (c < 50)) ? 40 : 210;
    }
  }
  const WedgeCornerFitter fitter;
  EXPECT_FALSE(fitter.fit(saddle, {50.3, 49.6}, 4).has_value());
  const cv::Mat flat(100, 100, CV_8UC1, cv::Scalar(90));
  EXPECT_FALSE(fitter.fit(flat, {50, 50}, 4).has_value());
  // Too near the border for its profiles.
  EXPECT_FALSE(fitter.fit(turned_square(10, 10, 40, 0.2, 1), {10, 10}, 4).has_value());
}

}  // namespace
}  // namespace scorpion::vehicle::measure
