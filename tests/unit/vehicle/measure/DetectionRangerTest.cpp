#include "vehicle/measure/DetectionRanger.hpp"

#include <gtest/gtest.h>

#include "vehicle/image/LensPresets.hpp"

namespace scorpion::vehicle::measure {
namespace {

const image::CameraIntrinsics kFront =
    image::CameraIntrinsics::from_fov(640, 360, 66, image::LensPresets::pi_camera3_flat_port());

// A square plate of side 0.30 m facing the camera at `range` straight ahead: its detection
// with a box and, when asked, the truth's five keypoints (centre, then the corners in order).
image::Detection plate(const std::string& cls, double range, bool keypoints) {
  image::Detection d;
  d.detector = "truth";
  d.cls = cls;
  d.distance_m = 9.9F;  // what the detector said
  const double h = 0.15;
  const double corners[4][2] = {{h, -h}, {h, h}, {-h, h}, {-h, -h}};
  float x0 = 1e9F, y0 = 1e9F, x1 = -1e9F, y1 = -1e9F;
  const auto c = *kFront.project({0, 0, range});
  if (keypoints) d.keypoints.push_back({static_cast<float>(c.x()), static_cast<float>(c.y())});
  for (const auto& q : corners) {
    const auto p = *kFront.project({q[0], q[1], range});
    const auto px = static_cast<float>(p.x()), py = static_cast<float>(p.y());
    x0 = std::min(x0, px), y0 = std::min(y0, py), x1 = std::max(x1, px), y1 = std::max(y1, py);
    if (keypoints) d.keypoints.push_back({px, py});
  }
  d.bbox_px = {x0, y0, x1, y1};
  return d;
}

TEST(DetectionRanger, ASizedClassGetsItsRangeAndSigmaOthersKeepTheirDetectorsWord) {
  DetectionRanger ranger(kFront, {{"marker_blue_square", 0.30}});
  std::vector<image::Detection> ds{plate("marker_blue_square", 2.0, true),
                                   plate("marker_blue_square", 3.0, false),
                                   plate("bottle", 2.0, false)};
  ranger.annotate(ds, 640, 360);
  EXPECT_NEAR(ds[0].distance_m, 2.0, 1e-4);  // from the corners
  EXPECT_GT(ds[0].distance_sigma_m, 0.0F);
  EXPECT_NEAR(ds[1].distance_m, 3.0, 0.03);  // from the box
  EXPECT_GT(ds[1].distance_sigma_m, ds[0].distance_sigma_m);
  EXPECT_EQ(ds[2].distance_m, 9.9F);  // no size: the detector's own
  EXPECT_EQ(ds[2].distance_sigma_m, 0.0F);
}

TEST(DetectionRanger, BoxesOfAFrameAtHalfTheResolutionUseTheScaledModel) {
  DetectionRanger ranger(kFront, {{"marker", 0.30}});
  auto d = plate("marker", 2.0, true);
  for (auto& v : d.bbox_px) v /= 2;
  for (auto& k : d.keypoints) k = {k[0] / 2, k[1] / 2};
  std::vector<image::Detection> ds{d};
  ranger.annotate(ds, 320, 180);
  EXPECT_NEAR(ds[0].distance_m, 2.0, 1e-3);
}

TEST(DetectionRanger, ADetectionThatCannotBeRangedSaysUnknown) {
  DetectionRanger ranger(kFront, {{"marker", 0.30}});
  auto d = plate("marker", 2.0, false);
  d.bbox_px = {0, 0, 640, 360};  // the whole frame: clipped both ways
  std::vector<image::Detection> ds{d};
  ranger.annotate(ds, 640, 360);
  EXPECT_EQ(ds[0].distance_m, 0.0F);
  EXPECT_EQ(ds[0].distance_sigma_m, 0.0F);
}

}  // namespace
}  // namespace scorpion::vehicle::measure
