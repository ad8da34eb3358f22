// Visual odometry on frames the synthetic down-looking camera renders at known poses: the
// position it reports against the truth, over textured and bare seabeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "vehicle/nav/VisualOdometry.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

using namespace scorpion::vehicle;
using nav::VisualOdometry;
using nav::VisualVerdict;

namespace {

constexpr double kSeabed = 5.0;

std::shared_ptr<const sim::render::PreparedScene> textured() {
  static const auto scene = [] {
    sim::render::Scene s = sim::render::Scene::default_scene();
    s.objects.clear();  // the seabed alone: what the odometry has to work with anywhere
    return std::make_shared<const sim::render::PreparedScene>(s);
  }();
  return scene;
}

std::shared_ptr<const sim::render::PreparedScene> bare() {
  sim::render::Scene s = textured()->scene();
  s.bare_seabed = true;
  return textured()->with(s);
}

Eigen::Quaterniond attitude(double roll_deg, double pitch_deg, double yaw_deg) {
  const double k = M_PI / 180;
  return Eigen::AngleAxisd(yaw_deg * k, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch_deg * k, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll_deg * k, Eigen::Vector3d::UnitX());
}

// Renders the down camera with the vehicle at (n, e, depth) and attitude q.
struct Rig {
  explicit Rig(std::shared_ptr<const sim::render::PreparedScene> scene)
      : camera(sim::render::SyntheticCamera::down(std::move(scene))),
        vo(camera->intrinsics(), camera->mount().r_body_cam(), camera->mount().offset_body_m) {}

  nav::VisualOdometryResult frame(double n, double e, double depth, const Eigen::Quaterniond& q,
                                  double t_s = 0) {
    sim::TruthPose p;
    p.position_ned = {n, e, depth};
    p.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
    std::vector<sim::camera::GroundTruthObject> objects;
    camera->render(p, t_s, bgr, objects);
    return vo.add_frame(bgr, q, kSeabed - depth);
  }

  std::unique_ptr<sim::render::SyntheticCamera> camera;
  VisualOdometry vo;
  cv::Mat bgr;
};

}  // namespace

TEST(VisualOdometry, AKnownMoveWithAttitudeChangeIsMeasuredToAFewMillimetres) {
  // Heading 0 and 40 deg: the level view keeps the keyframe's heading either way.
  for (const double yaw0 : {0.0, 40.0}) {
    Rig rig(textured());
    const auto first = rig.frame(0.3, -0.2, 3.0, attitude(0, 0, yaw0));
    ASSERT_EQ(first.verdict, VisualVerdict::kFirstFrame);
    EXPECT_TRUE(first.trusted());
    EXPECT_GT(first.texture, 0.03);
    // 6 cm north, 4 cm west, rolled 2 deg, pitched -1.5 deg, turned 3 deg.
    const auto r = rig.frame(0.36, -0.24, 3.0, attitude(2, -1.5, yaw0 + 3));
    ASSERT_EQ(r.verdict, VisualVerdict::kTracking) << r.response;
    std::printf(
        "heading %.0f: measured (%.4f, %.4f) m for (0.06, -0.04), peak %.3f, shift "
        "(%.2f, %.2f) px\n",
        yaw0, r.position_ne.x(), r.position_ne.y(), r.response, r.shift_px.x(), r.shift_px.y());
    EXPECT_NEAR(r.position_ne.x(), 0.06, 0.004);
    EXPECT_NEAR(r.position_ne.y(), -0.04, 0.004);
    EXPECT_GT(r.response, 0.1);
  }
}

TEST(VisualOdometry, WithoutAttitudeCompensationATiltWouldReadAsAMove) {
  // The same pair with the camera's true tilt hidden from the odometry: 2 deg of roll at 2 m is
  // about 7 cm of apparent motion, which the compensation removes.
  Rig rig(textured());
  rig.frame(0, 0, 3.0, attitude(0, 0, 0));
  const cv::Mat level = rig.bgr.clone();
  const Eigen::Quaterniond rolled = attitude(2, 0, 0);
  rig.frame(0, 0, 3.0, rolled);  // renders the rolled view into rig.bgr
  const auto& cam = *rig.camera;
  VisualOdometry told(cam.intrinsics(), cam.mount().r_body_cam(), cam.mount().offset_body_m);
  VisualOdometry untold(cam.intrinsics(), cam.mount().r_body_cam(), cam.mount().offset_body_m);
  ASSERT_TRUE(told.add_frame(level, attitude(0, 0, 0), 2.0).trusted());
  ASSERT_TRUE(untold.add_frame(level, attitude(0, 0, 0), 2.0).trusted());
  const auto a = told.add_frame(rig.bgr, rolled, 2.0);
  const auto b = untold.add_frame(rig.bgr, attitude(0, 0, 0), 2.0);
  ASSERT_TRUE(a.trusted());
  ASSERT_TRUE(b.trusted());
  EXPECT_LT(a.position_ne.norm(), 0.005);
  EXPECT_GT(b.position_ne.norm(), 0.05);
}

TEST(VisualOdometry, HoveringAddsNoDriftAndATransitFollowsTheTruth) {
  Rig rig(textured());
  // 20 s hovering at 10 Hz with the hull rocking (+-2 deg) and bobbing 1 cm: against the
  // keyframe, the error does not grow with the number of frames.
  double worst_hover = 0;
  for (int i = 0; i < 200; ++i) {
    const double t = i * 0.1;
    const double n = 0.01 * std::sin(0.7 * t), e = 0.01 * std::cos(0.5 * t);
    const auto r =
        rig.frame(n, e, 3.0 + 0.01 * std::sin(t),
                  attitude(2 * std::sin(1.3 * t), 1.5 * std::cos(0.9 * t), 2 * std::sin(0.2 * t)));
    ASSERT_TRUE(r.trusted()) << i << " " << nav::to_string(r.verdict);
    // The origin is the first frame's position (0, 0.01).
    worst_hover = std::max(worst_hover, (r.position_ne - Eigen::Vector2d(n, e - 0.01)).norm());
  }
  std::printf("hover 20 s: worst error %.4f m\n", worst_hover);
  EXPECT_LT(worst_hover, 0.008);

  // Then 2 m north-east at 0.2 m/s (several keyframes), heading turning 20 deg.
  Rig transit(textured());
  int keyframes = 0;
  Eigen::Vector2d last = Eigen::Vector2d::Zero();
  for (int i = 0; i <= 100; ++i) {
    const double s = i * 0.02;  // 2 cm per frame
    const auto r = transit.frame(s * 0.8, s * 0.6, 3.0, attitude(1, -1, 0.2 * i));
    ASSERT_TRUE(r.trusted()) << i << " " << nav::to_string(r.verdict) << " " << r.response;
    keyframes += r.new_keyframe ? 1 : 0;
    last = r.position_ne;
  }
  const double err = (last - Eigen::Vector2d(1.6, 1.2)).norm();
  std::printf("transit 2 m: error %.4f m (%.2f %%), %d keyframes\n", err, 100 * err / 2.0,
              keyframes);
  EXPECT_GT(keyframes, 3);
  EXPECT_LT(err, 0.03);
}

TEST(VisualOdometry, ABareSeabedIsJudgedTooFeatureless) {
  Rig rig(bare());
  for (int i = 0; i < 5; ++i) {
    const auto r = rig.frame(0.01 * i, 0, 3.0, attitude(0, 0, 0));
    EXPECT_EQ(r.verdict, VisualVerdict::kLowTexture);
    EXPECT_FALSE(r.trusted());
    EXPECT_LT(r.texture, rig.vo.config().min_texture);
  }
  // The textured seabed from the same height is well above the threshold.
  Rig sand(textured());
  const auto r = sand.frame(0, 0, 3.0, attitude(0, 0, 0));
  std::printf("texture: bare %.4f threshold %.3f textured %.4f\n",
              rig.frame(0, 0, 3.0, attitude(0, 0, 0)).texture, rig.vo.config().min_texture,
              r.texture);
  EXPECT_GT(r.texture, 3 * rig.vo.config().min_texture);
}

TEST(VisualOdometry, BadInputIsRefusedWithoutLosingTheKeyframe) {
  Rig rig(textured());
  ASSERT_TRUE(rig.frame(0, 0, 3.0, attitude(0, 0, 0)).trusted());
  const Eigen::Quaterniond q = attitude(0, 0, 0);
  EXPECT_EQ(rig.vo.add_frame(cv::Mat(), q, 2.0).verdict, VisualVerdict::kBadInput);
  EXPECT_EQ(rig.vo.add_frame(cv::Mat(50, 77, CV_8UC3, cv::Scalar(0)), q, 2.0).verdict,
            VisualVerdict::kBadInput);
  EXPECT_EQ(rig.vo.add_frame(cv::Mat(90, 160, CV_32FC1, cv::Scalar(0)), q, 2.0).verdict,
            VisualVerdict::kBadInput);
  EXPECT_EQ(rig.vo.add_frame(rig.bgr, q, std::nan("")).verdict, VisualVerdict::kBadInput);
  EXPECT_EQ(rig.vo.add_frame(rig.bgr, q, 500).verdict, VisualVerdict::kBadInput);
  EXPECT_EQ(rig.vo.add_frame(rig.bgr, Eigen::Quaterniond(0, 0, 0, 0), 2.0).verdict,
            VisualVerdict::kBadInput);
  const auto r = rig.frame(0.05, 0, 3.0, q);
  ASSERT_EQ(r.verdict, VisualVerdict::kTracking);
  EXPECT_NEAR(r.position_ne.x(), 0.05, 0.004);
}

TEST(VisualOdometry, ConfigurationAndMountErrorsNameTheField) {
  const auto k = sim::render::down_camera_intrinsics();
  const auto down = sim::render::CameraMount::down();
  nav::VisualOdometryConfig c;
  c.min_texture = -1;
  try {
    VisualOdometry vo(k, down.r_body_cam(), down.offset_body_m, c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_texture"), std::string::npos);
  }
  const auto front = sim::render::CameraMount::front();
  EXPECT_THROW(VisualOdometry(k, front.r_body_cam(), front.offset_body_m), std::invalid_argument);
}
