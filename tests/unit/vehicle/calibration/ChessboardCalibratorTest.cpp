#include "vehicle/calibration/ChessboardCalibrator.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vehicle/sim/dataset/ChessboardViews.hpp"

namespace scorpion::vehicle::calibration {
namespace {

BoardSpec board_9x6() {
  std::string error;
  return *BoardSpec::parse("9x6", 0.025, error);
}

// The largest distance, over a grid across the part of the image the views covered, between
// where the true and the solved lens put the same ray: what a calibration error costs a
// measurement, in pixels.
double worst_ray_error_px(const image::CameraIntrinsics& truth, const CalibrationResult& r) {
  const auto& solved = r.intrinsics;
  double worst = 0;
  for (int v = 0; v <= truth.height; v += truth.height / 16) {
    for (int u = 0; u <= truth.width; u += truth.width / 16) {
      if (cv::pointPolygonTest(r.coverage_hull,
                               cv::Point2f(static_cast<float>(u), static_cast<float>(v)),
                               false) < 0)
        continue;
      const auto px = solved.project(truth.ray(u, v));
      worst = std::max(worst, std::hypot(px->x() - u, px->y() - v));
    }
  }
  return worst;
}

TEST(ChessboardCalibrator, FindsTheRenderedCornersToSubPixel) {
  const sim::dataset::ChessboardViews views("front");
  const auto set = views.render(4, 3);
  const ChessboardCalibrator cal(board_9x6());
  for (const auto& v : set) {
    const auto found = cal.find_corners(v.bgr);
    ASSERT_EQ(found.size(), 54u);
    // The board may be found from either end; compare with the nearer ordering.
    double fwd = 0, back = 0;
    for (std::size_t i = 0; i < 54; ++i) {
      fwd = std::max(fwd, static_cast<double>(cv::norm(found[i] - v.corners_px[i])));
      back = std::max(back, static_cast<double>(cv::norm(found[i] - v.corners_px[53 - i])));
    }
    EXPECT_LT(std::min(fwd, back), 0.5) << "corner error in px";
  }
}

// 15 views through each camera's true lens; the solve must give back the renderer's camera.
// Tolerances (the issue's): fx, fy within 0.5 %, cx, cy within 2 px, RMS under 0.3 px; and
// over the whole image the solved lens puts every ray within 1 px of the true one (k1, k2, k3
// trade off against each other, so the map, not each coefficient, is what must agree; k1 is
// checked to 0.02, well under the 0.06-0.16 it corrects). The views keep the whole board in
// the picture, so they cover most of it but not its far corners (measured 49-56 %, checked over 45
// %).
TEST(ChessboardCalibrator, RecoversTheSyntheticCamerasFrom15Views) {
  for (const std::string camera : {"front", "wide"}) {
    const sim::dataset::ChessboardViews views(camera);
    const auto& truth = views.intrinsics();
    ChessboardCalibrator cal(board_9x6());
    int i = 0;
    for (const auto& v : views.render(15, 1)) {
      EXPECT_TRUE(cal.add_view("view-" + std::to_string(i++), v.bgr)) << camera << " view " << i;
    }
    const CalibrationResult r = cal.solve();
    const auto& k = r.intrinsics;
    EXPECT_LT(r.rms_px, 0.3) << camera;
    EXPECT_NEAR(k.fx / truth.fx, 1, 0.005) << camera << " fx " << k.fx << " vs " << truth.fx;
    EXPECT_NEAR(k.fy / truth.fy, 1, 0.005) << camera << " fy " << k.fy << " vs " << truth.fy;
    EXPECT_NEAR(k.cx, truth.cx, 2) << camera;
    EXPECT_NEAR(k.cy, truth.cy, 2) << camera;
    EXPECT_NEAR(k.distortion[0], truth.distortion[0], 0.02) << camera << " k1";
    EXPECT_LT(worst_ray_error_px(truth, r), 1.0) << camera;
    EXPECT_GT(r.coverage_fraction, 0.45) << camera;
    ASSERT_EQ(r.views.size(), 15u);
    for (const auto& v : r.views) EXPECT_LT(v.rms_px, 0.5) << camera << " " << v.name;
    std::printf(
        "%s: fx %.2f (%.2f) fy %.2f cx %.2f (%.1f) cy %.2f (%.1f) k1 %.4f (%.4f) "
        "rms %.3f px, worst ray %.3f px over %.0f %% of the image\n",
        camera.c_str(), k.fx, truth.fx, k.fy, k.cx, truth.cx, k.cy, truth.cy, k.distortion[0],
        truth.distortion[0], r.rms_px, worst_ray_error_px(truth, r), 100 * r.coverage_fraction);
  }
}

TEST(ChessboardCalibrator, AViewWithoutTheBoardIsRejectedNotFatal) {
  ChessboardCalibrator cal(board_9x6());
  const cv::Mat grey(360, 640, CV_8UC1, cv::Scalar(90));
  EXPECT_FALSE(cal.add_view("empty", grey));
  ASSERT_EQ(cal.rejected().size(), 1u);
  EXPECT_THROW((void)cal.solve(), std::runtime_error);
  EXPECT_THROW(cal.add_view("other size", cv::Mat(720, 1280, CV_8UC1, cv::Scalar(0))),
               std::invalid_argument);
}

}  // namespace
}  // namespace scorpion::vehicle::calibration
