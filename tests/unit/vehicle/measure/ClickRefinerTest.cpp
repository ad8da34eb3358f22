#include "vehicle/measure/ClickRefiner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace scorpion::vehicle::measure {
namespace {

// A dark square on a light ground, 60 px a side, its corner at (x0, y0) in OpenCV's
// pixel-centre coordinates (pixel c covers c - 0.5 .. c + 0.5), each pixel shaded by its exact
// share of the square.
cv::Mat square_at(double x0, double y0) {
  cv::Mat img(120, 160, CV_8UC1);
  auto share = [](double lo, double hi, double c) {
    return std::clamp(std::min(hi, c + 0.5) - std::max(lo, c - 0.5), 0.0, 1.0);
  };
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const double a = share(x0, x0 + 60, c) * share(y0, y0 + 60, r);
      img.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(std::lround(200 - 160 * a));
    }
  }
  return img;
}

TEST(ClickRefiner, AClickNearACornerLandsOnIt) {
  const cv::Mat img = square_at(40.37, 30.61);
  const ClickRefiner r;
  const cv::Point2d truth(40.37, 30.61);
  for (const cv::Point2d& off :
       {cv::Point2d(1.6, -1.2), cv::Point2d(-2, 2), cv::Point2d(0.4, 1.8)}) {
    const auto got = r.refine(img, truth + off);
    EXPECT_EQ(got.kind, ClickRefiner::Kind::kCorner);
    EXPECT_LT(std::hypot(got.point.x - truth.x, got.point.y - truth.y), 0.3)
        << got.point << " vs " << truth;
  }
}

TEST(ClickRefiner, AClickNearAnEdgeMovesOntoItAndNotAlongIt) {
  const cv::Mat img = square_at(40.37, 30.61);
  const ClickRefiner r;
  // The left edge (x = 40.37), clicked 2 px off at y = 60.
  const auto got = r.refine(img, {42.4, 60.0});
  EXPECT_EQ(got.kind, ClickRefiner::Kind::kEdge);
  EXPECT_NEAR(got.point.x, 40.37, 0.3);
  EXPECT_NEAR(got.point.y, 60.0, 0.05);
}

TEST(ClickRefiner, FlatImageOrTheBorderKeepsTheClick) {
  const cv::Mat flat(120, 160, CV_8UC1, cv::Scalar(90));
  const ClickRefiner r;
  const auto a = r.refine(flat, {80.2, 60.7});
  EXPECT_EQ(a.kind, ClickRefiner::Kind::kNone);
  EXPECT_DOUBLE_EQ(a.point.x, 80.2);
  const auto b = r.refine(square_at(40, 30), {1, 1});
  EXPECT_EQ(b.kind, ClickRefiner::Kind::kNone);
  EXPECT_EQ(r.refine(cv::Mat(), {5, 5}).kind, ClickRefiner::Kind::kNone);
}

}  // namespace
}  // namespace scorpion::vehicle::measure
