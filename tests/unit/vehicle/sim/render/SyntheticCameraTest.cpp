#include "vehicle/sim/render/SyntheticCamera.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/unit/vehicle/sim/render/RenderTestScenes.hpp"

namespace scorpion::vehicle::sim::render {
namespace {
using testing::default_prepared;
using testing::pose;
using testing::with_objects;

std::unique_ptr<SyntheticCamera> make(const std::string& which,
                                      std::shared_ptr<const PreparedScene> scene) {
  return which == "front" ? SyntheticCamera::front(std::move(scene))
                          : SyntheticCamera::wide(std::move(scene));
}

cv::Mat render(SyntheticCamera& cam, const sim::TruthPose& p, double t = 0,
               std::vector<camera::GroundTruthObject>* objects = nullptr) {
  cv::Mat img;
  std::vector<camera::GroundTruthObject> local;
  cam.render(p, t, img, objects ? *objects : local);
  return img;
}

cv::Mat grey_float(const cv::Mat& bgr) {
  cv::Mat g, f;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  g.convertTo(f, CV_64F);
  return f;
}

const camera::GroundTruthObject* find(const std::vector<camera::GroundTruthObject>& objects,
                                      int id) {
  for (const auto& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

// Moving the vehicle 0.5 m must move the seabed in the image by what the intrinsics predict:
// measured from the images by phase correlation of a seabed patch around the image centre,
// predicted by projecting the seabed point under the centre before and after the move.
struct ShiftCase {
  std::string camera;
  double d_north, d_east;
};
void PrintTo(const ShiftCase& c, std::ostream* os) {
  *os << c.camera << " moved " << c.d_north << " m north, " << c.d_east << " m east";
}
class SeabedShift : public ::testing::TestWithParam<ShiftCase> {};

TEST_P(SeabedShift, MatchesTheIntrinsicsWithinTenPercent) {
  const ShiftCase c = GetParam();
  auto cam = make(c.camera, with_objects({}));
  const auto& k = cam->intrinsics();
  const sim::TruthPose a = pose(0.3, -0.2, 2.5);
  const sim::TruthPose b = pose(0.3 + c.d_north, -0.2 + c.d_east, 2.5);
  const cv::Mat ia = grey_float(render(*cam, a)), ib = grey_float(render(*cam, b));

  // Predicted: a seabed point near the image centre, projected before and after the move.
  const auto pa = cam->mount().camera_pose(a), pb = cam->mount().camera_pose(b);
  ASSERT_TRUE(pa && pb);
  const Eigen::Vector3d ray = pa->r_world_cam * k.ray(k.cx, k.cy);
  const double seabed = cam->scene().scene().seabed_depth_m;
  const Eigen::Vector3d point =
      pa->position_ned + ray * ((seabed - pa->position_ned.z()) / ray.z());
  const auto before = k.project(pa->to_camera(point));
  const auto after = k.project(pb->to_camera(point));
  ASSERT_TRUE(before && after);
  const Eigen::Vector2d predicted = *after - *before;

  // Measured: the seabed patch around that point in the first image, found in the second by
  // normalised cross-correlation over +-100 px (block matching: a small patch, so the
  // perspective stretch of a 0.5 m move, about 15 % for the wide camera, barely blurs the
  // match), refined to sub-pixel by a parabola through the peak.
  constexpr int kHalf = 24, kSearch = 100;
  const cv::Point p0(static_cast<int>(std::lround(before->x())),
                     static_cast<int>(std::lround(before->y())));
  cv::Mat templ, area, score;
  ia(cv::Rect(p0.x - kHalf, p0.y - kHalf, 2 * kHalf, 2 * kHalf)).convertTo(templ, CV_32F);
  const cv::Rect search = cv::Rect(p0.x - kHalf - kSearch, p0.y - kHalf - kSearch,
                                   2 * (kHalf + kSearch), 2 * (kHalf + kSearch)) &
                          cv::Rect(0, 0, ia.cols, ia.rows);
  ib(search).convertTo(area, CV_32F);
  cv::matchTemplate(area, templ, score, cv::TM_CCOEFF_NORMED);
  double best = 0;
  cv::Point at;
  cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
  ASSERT_GT(best, 0.6) << "no clear match for the seabed patch";
  auto refine = [&](int dx, int dy) {
    const cv::Point lo = at - cv::Point(dx, dy), hi = at + cv::Point(dx, dy);
    if (lo.x < 0 || lo.y < 0 || hi.x >= score.cols || hi.y >= score.rows) return 0.0;
    const double l = score.at<float>(lo), m = score.at<float>(at), h = score.at<float>(hi);
    const double den = l - 2 * m + h;
    return den < 0 ? 0.5 * (l - h) / den : 0.0;
  };
  const cv::Point2d measured(search.x + at.x + refine(1, 0) + kHalf - p0.x,
                             search.y + at.y + refine(0, 1) + kHalf - p0.y);

  const double err = std::hypot(measured.x - predicted.x(), measured.y - predicted.y());
  std::printf("%s: predicted (%.2f, %.2f) px, measured (%.2f, %.2f) px, error %.1f %%\n",
              c.camera.c_str(), predicted.x(), predicted.y(), measured.x, measured.y,
              100 * err / predicted.norm());
  EXPECT_GT(predicted.norm(), 10) << "the move should be a clear shift";
  EXPECT_LT(err, 0.10 * predicted.norm())
      << c.camera << ": predicted (" << predicted.x() << ", " << predicted.y() << ") px, measured ("
      << measured.x << ", " << measured.y << ") px";
}

INSTANTIATE_TEST_SUITE_P(SurgeAndSway, SeabedShift,
                         ::testing::Values(ShiftCase{"front", 0.5, 0}, ShiftCase{"front", 0, 0.5},
                                           ShiftCase{"wide", 0.5, 0}, ShiftCase{"wide", 0, 0.5}),
                         [](const ::testing::TestParamInfo<ShiftCase>& p) {
                           return p.param.camera + (p.param.d_north != 0 ? "_surge" : "_sway");
                         });

TEST(SyntheticCamera, SamePoseAndTimeGiveTheSameImage) {
  auto cam = SyntheticCamera::front(default_prepared());
  std::vector<camera::GroundTruthObject> first, second, other;
  const cv::Mat a = render(*cam, pose(0.2, 0.1, 2.6, 2, -3, 10), 4.25, &first);
  render(*cam, pose(1, -1, 3, 0, 10, 40), 7.0, &other);
  const cv::Mat b = render(*cam, pose(0.2, 0.1, 2.6, 2, -3, 10), 4.25, &second);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].id, second[i].id);
    EXPECT_EQ(first[i].bbox_px, second[i].bbox_px);
  }
  // And a second camera over the same shared scene agrees with the first.
  auto twin = SyntheticCamera::front(default_prepared());
  EXPECT_EQ(cv::norm(a, render(*twin, pose(0.2, 0.1, 2.6, 2, -3, 10), 4.25), cv::NORM_INF), 0);
}

TEST(SyntheticCamera, DefaultStartSeesTheSceneFromBothCameras) {
  for (const std::string which : {"front", "wide"}) {
    auto cam = make(which, default_prepared());
    std::vector<camera::GroundTruthObject> objects;
    const cv::Mat img = render(*cam, pose(0, 0, 2.5), 0, &objects);
    EXPECT_EQ(img.size(), cv::Size(640, 360));
    EXPECT_EQ(img.type(), CV_8UC3);
    for (const int id : {1, 5, 6}) {  // the T, the pipe, the cracked panel
      EXPECT_NE(find(objects, id), nullptr) << which << " camera misses object " << id;
    }
    for (const auto& o : objects) {
      EXPECT_GE(o.bbox_px[0], 0);
      EXPECT_GE(o.bbox_px[1], 0);
      EXPECT_LE(o.bbox_px[2], 640);
      EXPECT_LE(o.bbox_px[3], 360);
      EXPECT_GT(o.visible_fraction, 0);
      EXPECT_LE(o.visible_fraction, 1);
      EXPECT_GT(o.distance_m, 1);
      EXPECT_LT(o.distance_m, 15);
    }
  }
}

// The ground-truth box of every object holds the pixels the object changes: render the scene
// with and without it and compare.
TEST(SyntheticCamera, GroundTruthBoxesHoldTheObjectsPixels) {
  const Scene& full = default_prepared()->scene();
  for (const std::string which : {"front", "wide"}) {
    auto cam = make(which, default_prepared());
    std::vector<camera::GroundTruthObject> objects;
    const cv::Mat with = render(*cam, pose(0, 0, 2.5), 1.0, &objects);
    for (std::size_t idx = 0; idx < full.objects.size(); ++idx) {
      const int id = std::visit([](const auto& o) { return o.id; }, full.objects[idx]);
      const camera::GroundTruthObject* gt = find(objects, id);
      if (gt == nullptr) continue;
      std::vector<SceneObject> rest = full.objects;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(idx));
      auto without_cam = make(which, with_objects(rest));
      const cv::Mat without = render(*without_cam, pose(0, 0, 2.5), 1.0);
      cv::Mat diff, changed;
      cv::absdiff(with, without, diff);
      cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
      cv::threshold(diff, changed, 0, 255, cv::THRESH_BINARY);
      const int total = cv::countNonZero(changed);
      ASSERT_GT(total, 0) << which << ": object " << id << " in the list changes no pixel";
      const cv::Rect box(cv::Point(static_cast<int>(std::floor(gt->bbox_px[0])) - 1,
                                   static_cast<int>(std::floor(gt->bbox_px[1])) - 1),
                         cv::Point(static_cast<int>(std::ceil(gt->bbox_px[2])) + 1,
                                   static_cast<int>(std::ceil(gt->bbox_px[3])) + 1));
      const cv::Rect inside = box & cv::Rect(0, 0, with.cols, with.rows);
      const int in_box = cv::countNonZero(changed(inside));
      EXPECT_GE(in_box, 0.99 * total) << which << " " << gt->cls.data() << ": " << total - in_box
                                      << " of " << total << " changed pixels outside its box";
      // And the box is not much bigger than what changed (pixels count where their centre's
      // ray hits the object, so a small object loses about a pixel along each edge).
      const cv::Rect tight = cv::boundingRect(changed);
      const cv::Rect exact(cv::Point(static_cast<int>(std::floor(gt->bbox_px[0])),
                                     static_cast<int>(std::floor(gt->bbox_px[1]))),
                           cv::Point(static_cast<int>(std::ceil(gt->bbox_px[2])),
                                     static_cast<int>(std::ceil(gt->bbox_px[3]))));
      const double iou = static_cast<double>((tight & exact).area()) / (tight | exact).area();
      const bool small = exact.area() < 400;
      const bool translucent = std::string(gt->cls.data()) == "jellyfish";
      EXPECT_GT(iou, small || translucent ? 0.45 : 0.7)
          << which << " " << gt->cls.data() << ": box " << exact << " vs pixels " << tight;
    }
  }
}

TEST(SyntheticCamera, TheTMarkerIsRedOnYellowInsideItsBox) {
  auto cam = SyntheticCamera::front(default_prepared());
  std::vector<camera::GroundTruthObject> objects;
  const cv::Mat img = render(*cam, pose(0, 0, 2.5), 0, &objects);
  const camera::GroundTruthObject* t = find(objects, 1);
  ASSERT_NE(t, nullptr);
  EXPECT_STREQ(t->cls.data(), "marker_red_T");
  const cv::Rect box(cv::Point(static_cast<int>(t->bbox_px[0]), static_cast<int>(t->bbox_px[1])),
                     cv::Point(static_cast<int>(t->bbox_px[2]), static_cast<int>(t->bbox_px[3])));
  int reddish = 0, yellowish = 0;
  for (int v = box.y; v < box.y + box.height; ++v) {
    for (int u = box.x; u < box.x + box.width; ++u) {
      const cv::Vec3b p = img.at<cv::Vec3b>(v, u);
      if (p[2] > p[1] + 8 && p[2] > p[0] + 8) ++reddish;     // red over green and blue
      if (p[1] > p[0] + 30 && p[2] > p[0] + 5) ++yellowish;  // red and green over blue
    }
  }
  EXPECT_GT(reddish, 0.08 * box.area()) << "the red T";
  EXPECT_GT(yellowish, 0.3 * box.area())
      << "the yellow plate; centre pixel " << img.at<cv::Vec3b>(box.y + box.height / 2, box.x + 3);
  // Outside the box, none of the seabed is that red.
  int red_outside = 0;
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      const cv::Vec3b p = img.at<cv::Vec3b>(v, u);
      if (!box.contains({u, v}) && p[2] > p[1] + 8 && p[2] > p[0] + 8) ++red_outside;
    }
  }
  const camera::GroundTruthObject* red_circle = find(objects, 4);
  const double allowed =
      red_circle ? static_cast<double>((red_circle->bbox_px[2] - red_circle->bbox_px[0]) *
                                       (red_circle->bbox_px[3] - red_circle->bbox_px[1]))
                 : 0.0;
  EXPECT_LE(red_outside, allowed + 20);
}

// The T's keypoints are its plate's centre and corners as drawn: just inside each corner the
// picture is the yellow plate, just outside it the seabed; and no other class has keypoints.
TEST(SyntheticCamera, TheTMarkersKeypointsAreItsPlatesCornersInThePicture) {
  auto cam = SyntheticCamera::front(default_prepared());
  std::vector<camera::GroundTruthObject> objects;
  const cv::Mat img = render(*cam, pose(0, 0, 2.5), 0, &objects);
  const camera::GroundTruthObject* t = find(objects, 1);
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->keypoint_count, 5);
  const auto yellow = [&](double u, double v) {
    const cv::Vec3b p =
        img.at<cv::Vec3b>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u)));
    return p[1] > p[0] + 30 && p[2] > p[0] + 5;
  };
  const auto& c = t->keypoints_px[0];
  const cv::Vec3b centre =
      img.at<cv::Vec3b>(static_cast<int>(std::lround(c[1])), static_cast<int>(std::lround(c[0])));
  EXPECT_TRUE(centre[2] > centre[1] + 8 && centre[2] > centre[0] + 8)
      << "the T's stem at the centre";
  for (int i = 1; i < 5; ++i) {
    const auto& k = t->keypoints_px[i];
    const double ku = k[0], kv = k[1];
    const double du = static_cast<double>(c[0]) - ku, dv = static_cast<double>(c[1]) - kv,
                 n = std::hypot(du, dv);
    EXPECT_TRUE(yellow(ku + 4 * du / n, kv + 4 * dv / n)) << "inside corner " << i;
    EXPECT_FALSE(yellow(ku - 4 * du / n, kv - 4 * dv / n)) << "outside corner " << i;
    EXPECT_GE(k[0], t->bbox_px[0] - 1);
    EXPECT_LE(k[0], t->bbox_px[2] + 1);
  }
  // Local +x (the T's bar) points north, away from a vehicle looking north: corners 1 and 2
  // are the far ones, higher in the picture.
  EXPECT_LT(t->keypoints_px[1][1], t->keypoints_px[4][1]);
  EXPECT_LT(t->keypoints_px[2][1], t->keypoints_px[3][1]);
  for (const auto& o : objects) {
    if (o.id != 1 && std::string(o.cls.data()).rfind("marker", 0) != 0) {
      EXPECT_EQ(o.keypoint_count, 0) << o.cls.data();
    }
  }
}

TEST(SyntheticCamera, PipeEndpointsAreTheProjectedAxisEnds) {
  auto cam = SyntheticCamera::front(default_prepared());
  std::vector<camera::GroundTruthObject> objects;
  render(*cam, pose(0, 0, 2.5), 0, &objects);
  const camera::GroundTruthObject* pipe = find(objects, 5);
  ASSERT_NE(pipe, nullptr);
  ASSERT_TRUE(pipe->has_endpoints);
  const auto& e = pipe->endpoints_px;
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(e[2 * i], pipe->bbox_px[0] - 1);
    EXPECT_LE(e[2 * i], pipe->bbox_px[2] + 1);
    EXPECT_GE(e[2 * i + 1], pipe->bbox_px[1] - 1);
    EXPECT_LE(e[2 * i + 1], pipe->bbox_px[3] + 1);
  }
  // 1.0 m at about its distance: the pixel length is the focal length over the range, give or
  // take the foreshortening of a pipe lying on the seabed.
  const double px = std::hypot(e[2] - e[0], e[3] - e[1]);
  const double k = cam->intrinsics().fx / static_cast<double>(pipe->distance_m);
  EXPECT_GT(px, 0.3 * k);
  EXPECT_LT(px, 1.1 * k);
  for (const auto& o : objects) {
    if (o.id != 5) {
      EXPECT_FALSE(o.has_endpoints) << o.cls.data();
    }
  }
}

TEST(SyntheticCamera, FarThingsFadeIntoTheWater) {
  // The same red square near and far: the far one is closer to the water's colour.
  auto square_at = [](double north) {
    Marker m;
    m.id = 1;
    m.cls = "marker_red_square";
    m.centre_ne = {north, 0};
    m.size_m = 0.8;
    m.colour = {0.04, 0.05, 0.8};
    return m;
  };
  auto mean_in_box = [&square_at](int north_m) {
    auto cam = SyntheticCamera::front(with_objects({square_at(north_m)}));
    std::vector<camera::GroundTruthObject> objects;
    const cv::Mat img = render(*cam, pose(0, 0, 2.5), 0, &objects);
    EXPECT_EQ(objects.size(), 1u);
    const auto& b = objects.at(0).bbox_px;
    const double w = static_cast<double>(b[2] - b[0]), h = static_cast<double>(b[3] - b[1]);
    const cv::Rect inner(static_cast<int>(static_cast<double>(b[0]) + 0.3 * w),
                         static_cast<int>(static_cast<double>(b[1]) + 0.3 * h),
                         std::max(1, static_cast<int>(0.4 * w)),
                         std::max(1, static_cast<int>(0.4 * h)));
    const cv::Scalar water = cv::mean(img(cv::Rect(0, 0, img.cols, 6)));
    const cv::Scalar object = cv::mean(img(inner));
    return cv::norm(object - water);
  };
  const double near = mean_in_box(3), far = mean_in_box(9);
  EXPECT_LT(far, 0.6 * near) << "near " << near << ", far " << far;
}

TEST(SyntheticCamera, MurkierWaterLowersContrast) {
  auto contrast = [](double turbidity) {
    Scene s = default_prepared()->scene();
    s.water.turbidity = turbidity;
    auto cam = SyntheticCamera::front(default_prepared()->with(s));
    std::vector<camera::GroundTruthObject> objects;
    const cv::Mat img = render(*cam, pose(0, 0, 2.5), 0, &objects);
    cv::Scalar mean, dev;
    cv::meanStdDev(grey_float(img)(cv::Rect(0, 180, 640, 180)), mean, dev);
    return dev[0] / mean[0];
  };
  const double clear = contrast(0.5), coastal = contrast(1.0), murky = contrast(3.0);
  EXPECT_GT(clear, coastal);
  EXPECT_GT(coastal, murky);
  EXPECT_LT(murky, 0.7 * coastal);
}

TEST(SyntheticCamera, OpenWaterShowsNothing) {
  struct View {
    std::string camera;
    double pitch_deg;
  };
  for (const View& v : {View{"front", 60}, View{"wide", 85}}) {
    auto cam = make(v.camera, default_prepared());
    std::vector<camera::GroundTruthObject> objects;
    // Facing south, away from every object, nose up so that even the lowest ray of the image
    // rises: water, and the light of the surface above.
    const cv::Mat img = render(*cam, pose(0, 0, 2.5, 0, v.pitch_deg, 180), 0, &objects);
    EXPECT_TRUE(objects.empty()) << v.camera << " lists " << objects.size() << " objects";
    // No texture anywhere: only the smooth gradient of the water and the surface.
    cv::Mat lap;
    cv::Laplacian(grey_float(img), lap, CV_64F);
    cv::Scalar m, dev;
    cv::meanStdDev(lap, m, dev);
    EXPECT_LT(dev[0], 1.0) << v.camera;
  }
}

TEST(SyntheticCamera, BadPosesRenderWaterAndListNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  sim::TruthPose below = pose(0, 0, 8.0);  // the seabed is at 5 m
  sim::TruthPose nan_position = pose(0, 0, 2.5);
  nan_position.position_ned[1] = nan;
  sim::TruthPose nan_attitude = pose(0, 0, 2.5);
  nan_attitude.attitude_wxyz[2] = nan;
  sim::TruthPose zero_quaternion = pose(0, 0, 2.5);
  zero_quaternion.attitude_wxyz = {0, 0, 0, 0};
  sim::TruthPose infinite = pose(0, 0, 2.5);
  infinite.position_ned[0] = std::numeric_limits<double>::infinity();
  for (const std::string which : {"front", "wide"}) {
    auto cam = make(which, default_prepared());
    for (const auto& p : {below, nan_position, nan_attitude, zero_quaternion, infinite}) {
      std::vector<camera::GroundTruthObject> objects{camera::GroundTruthObject{}};
      cv::Mat img;
      cam->render(p, 0, img, objects);
      EXPECT_TRUE(objects.empty());
      ASSERT_EQ(img.size(), cv::Size(640, 360));
      cv::Mat lap;
      cv::Laplacian(grey_float(img), lap, CV_64F);
      cv::Scalar m, dev;
      cv::meanStdDev(lap, m, dev);
      EXPECT_LT(dev[0], 1.0) << which << ": expected plain water";
    }
    // A NaN time does not crash either (the jellyfish hold still).
    std::vector<camera::GroundTruthObject> objects;
    cv::Mat img;
    cam->render(pose(0, 0, 2.5), nan, img, objects);
    EXPECT_FALSE(objects.empty());
  }
}

TEST(SyntheticCamera, JellyfishDriftAndPulseWithTime) {
  auto cam = SyntheticCamera::front(default_prepared());
  std::vector<camera::GroundTruthObject> a, b;
  render(*cam, pose(0, 0, 2.5), 0.0, &a);
  render(*cam, pose(0, 0, 2.5), 3.0, &b);
  const camera::GroundTruthObject* ja = find(a, 9);
  const camera::GroundTruthObject* jb = find(b, 9);
  ASSERT_NE(ja, nullptr);
  ASSERT_NE(jb, nullptr);
  EXPECT_STREQ(ja->cls.data(), "jellyfish");
  EXPECT_NE(ja->bbox_px, jb->bbox_px);
  // The seabed things stay where they are.
  EXPECT_EQ(find(a, 1)->bbox_px, find(b, 1)->bbox_px);
}

TEST(SyntheticCamera, ReusesTheCallersImageAndResizesAWrongOne) {
  auto cam = SyntheticCamera::wide(default_prepared(), 320, 180);
  cv::Mat img(10, 10, CV_8UC1);
  std::vector<camera::GroundTruthObject> objects;
  cam->render(pose(0, 0, 2.5), 0, img, objects);
  EXPECT_EQ(img.size(), cv::Size(320, 180));
  EXPECT_EQ(img.type(), CV_8UC3);
  const uchar* data = img.data;
  cam->render(pose(0.1, 0, 2.5), 0, img, objects);
  EXPECT_EQ(img.data, data);
}

}  // namespace
}  // namespace scorpion::vehicle::sim::render
