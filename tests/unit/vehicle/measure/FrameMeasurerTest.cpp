#include "vehicle/measure/FrameMeasurer.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace scorpion::vehicle::measure {
namespace {

image::CameraIntrinsics camera() {
  return image::CameraIntrinsics::from_fov(640, 360, 66, {});
}

std::string error_of(const FrameMeasurer& m, const cv::Mat& img, const PointPair& ref, double len,
                     const std::vector<PointPair>& targets) {
  try {
    (void)m.measure(img, ref, len, targets);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

// On a flat picture nothing is refined: the clicks stand, and a target twice the reference's
// span (facing the camera, no lens) is twice its length.
TEST(FrameMeasurer, FlatPictureKeepsTheClicksAndScalesByTheReference) {
  const cv::Mat img(360, 640, CV_8UC3, cv::Scalar(90, 100, 80));
  const FrameMeasurer m(camera(), 0);
  const auto r = m.measure(img, {{300, 180}, {340, 180}}, 0.2, {{{300, 200}, {380, 200}}});
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_EQ(r.targets[0].a.kind, ClickRefiner::Kind::kNone);
  EXPECT_NEAR(r.targets[0].length.length_m, 0.4, 1e-3);
  EXPECT_NEAR(r.plane_distance_m, 0.2 * camera().fx / 40, 1e-2);
  EXPECT_GT(r.targets[0].length.sigma_m, 0);
}

// A picture at half the calibration's resolution: the intrinsics are scaled, the distance
// to the plane is the same.
TEST(FrameMeasurer, APictureAtAnotherResolutionOfTheSameShapeIsScaled) {
  const cv::Mat full(360, 640, CV_8UC3, cv::Scalar(90, 100, 80));
  const cv::Mat half(180, 320, CV_8UC3, cv::Scalar(90, 100, 80));
  const FrameMeasurer m(camera(), 0);
  const auto a = m.measure(full, {{300, 180}, {340, 180}}, 0.2, {{{300, 200}, {380, 200}}});
  const auto b = m.measure(half, {{150, 90}, {170, 90}}, 0.2, {{{150, 100}, {190, 100}}});
  EXPECT_NEAR(a.plane_distance_m, b.plane_distance_m, 0.02 * a.plane_distance_m);
  EXPECT_NEAR(b.targets[0].length.length_m, 0.4, 0.01);
}

TEST(FrameMeasurer, NamesTheFieldThatIsWrong) {
  const cv::Mat img(360, 640, CV_8UC3, cv::Scalar(90, 100, 80));
  const FrameMeasurer m(camera());
  const PointPair ref{{300, 180}, {340, 180}};
  const std::vector<PointPair> t{{{10, 10}, {50, 50}}};
  EXPECT_EQ(error_of(m, cv::Mat(), ref, 0.2, t).rfind("image:", 0), 0u);
  EXPECT_EQ(error_of(m, cv::Mat(300, 300, CV_8UC3), ref, 0.2, t).rfind("image:", 0), 0u);
  EXPECT_EQ(error_of(m, img, ref, -1, t).rfind("reference_length_m:", 0), 0u);
  EXPECT_EQ(error_of(m, img, ref, 0.2, {}).rfind("targets:", 0), 0u);
  EXPECT_EQ(error_of(m, img, {{300, 180}, {302, 181}}, 0.2, t).rfind("reference:", 0), 0u);
  EXPECT_EQ(error_of(m, img, {{-5, 180}, {340, 180}}, 0.2, t).rfind("reference:", 0), 0u);
  const std::string far = error_of(m, img, ref, 0.2, {t[0], {{10, 10}, {700, 10}}});
  EXPECT_EQ(far.rfind("targets[1]:", 0), 0u) << far;
  EXPECT_NE(far.find("outside the 640x360 picture"), std::string::npos) << far;
}

}  // namespace
}  // namespace scorpion::vehicle::measure
