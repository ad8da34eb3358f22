// The caliper on the simulator's pictures: markers of known size on the seabed seen through
// the wide camera's true lens, clicked with a pixel of noise, refined and measured against a
// 0.30 m reference marker.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vehicle/measure/Caliper.hpp"
#include "vehicle/measure/ClickRefiner.hpp"
#include "vehicle/sim/render/CameraMount.hpp"
#include "vehicle/sim/render/PreparedScene.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

namespace scorpion::vehicle::measure {
namespace {

namespace render = sim::render;

constexpr double kSeabed = 5.0;

render::Marker square(int id, double north, double east, double size, double yaw) {
  render::Marker m;
  m.id = id;
  m.cls = "marker_square";
  m.shape = render::MarkerShape::kSquare;
  m.centre_ne = {north, east};
  m.size_m = size;
  m.yaw_rad = yaw;
  m.colour = {0.75, 0.70, 0.10};  // a light plate on the darker gravel
  return m;
}

// The corners of a square marker in the world, in order around it.
std::vector<Eigen::Vector3d> corners(const render::Marker& m) {
  std::vector<Eigen::Vector3d> out;
  const double h = m.size_m / 2, c = std::cos(m.yaw_rad), s = std::sin(m.yaw_rad);
  for (const auto& [x, y] :
       {std::pair{h, h}, std::pair{-h, h}, std::pair{-h, -h}, std::pair{h, -h}}) {
    out.emplace_back(m.centre_ne.x() + c * x - s * y, m.centre_ne.y() + s * x + c * y,
                     kSeabed - 0.002);
  }
  return out;
}

struct Case {
  double altitude_m;
  double relative_error;
  double relative_sigma;
};

// Every length within 10 %, nine in ten within 5 %, the RMS under 3.5 %, and the stated
// uncertainty honest (most errors within two of its sigmas).
TEST(MeasureOnRenders, MarkerSidesThroughTheWideLens) {
  // A reference 0.30 m marker in the middle, targets of other sizes out towards the edges
  // and corners of the picture, where the barrel is strongest.
  std::vector<render::Marker> targets{
      square(2, 0.55, 0.9, 0.20, 0.3), square(3, -0.5, -0.95, 0.25, -0.5),
      square(4, 0.45, -0.6, 0.40, 0.1), square(5, -0.45, 0.45, 0.15, 0.8)};
  const render::Marker ref = square(1, 0.0, 0.0, 0.30, 0.2);
  render::Scene scene;
  scene.seabed_depth_m = kSeabed;
  scene.water.turbidity = 0.5;
  scene.objects.emplace_back(ref);
  for (const auto& t : targets) scene.objects.emplace_back(t);
  const auto prepared = std::make_shared<const render::PreparedScene>(scene);
  auto cam = render::SyntheticCamera::wide(prepared);
  const auto& k = cam->intrinsics();
  const ClickRefiner refiner;
  std::mt19937 rng(7);
  std::normal_distribution<double> click(0.0, 1.0);
  std::vector<Case> cases;
  double worst = 0;
  for (const double altitude : {1.0, 1.3, 1.6}) {
    // Straight down, the picture's x along east.
    render::CameraPose want;
    want.position_ned = {0, 0, kSeabed - altitude};
    want.r_world_cam.col(0) = Eigen::Vector3d::UnitY();
    want.r_world_cam.col(1) = -Eigen::Vector3d::UnitX();
    want.r_world_cam.col(2) = Eigen::Vector3d::UnitZ();
    const sim::TruthPose pose = cam->mount().vehicle_pose(want);
    cv::Mat bgr;
    std::vector<sim::camera::GroundTruthObject> objects;
    cam->render(pose, 0, bgr, objects);
    const auto cam_pose = *cam->mount().camera_pose(pose);
    if (const char* dump = std::getenv("SCORPION_MEASURE_DUMP")) {
      cv::Mat vis;
      cv::resize(bgr, vis, {}, 3, 3, cv::INTER_NEAREST);
      for (const auto& t : targets) {
        for (const auto& c : corners(t)) {
          const Eigen::Vector2d px = *k.project(cam_pose.to_camera(c));
          cv::circle(vis,
                     cv::Point(static_cast<int>(px.x() * 3 + 1), static_cast<int>(px.y() * 3 + 1)),
                     2, {0, 0, 255}, -1);
        }
      }
      cv::imwrite(std::string(dump) + "/measure-" + std::to_string(altitude) + ".png", vis);
    }
    auto clicked = [&](const Eigen::Vector3d& world) {
      const Eigen::Vector2d truth = *k.project(cam_pose.to_camera(world));
      const cv::Point2d noisy(truth.x() + click(rng), truth.y() + click(rng));
      const auto r = refiner.refine(bgr, noisy);
      if (std::getenv("SCORPION_MEASURE_LOG")) {
        std::printf("click kind %d err before %.2f after %.2f\n", static_cast<int>(r.kind),
                    std::hypot(noisy.x - truth.x(), noisy.y - truth.y()),
                    std::hypot(r.point.x - truth.x(), r.point.y - truth.y()));
      }
      return std::pair{Eigen::Vector2d(r.point.x, r.point.y), r.sigma_px};
    };
    const auto rc = corners(ref);
    const auto [ra, sa] = clicked(rc[0]);
    const auto [rb, sb] = clicked(rc[1]);
    const Caliper caliper(k, Segment{ra, rb, sa, sb}, ref.size_m, 5);
    EXPECT_NEAR(caliper.plane_distance_m(), altitude, 0.05 * altitude);
    for (const auto& t : targets) {
      const auto tc = corners(t);
      bool whole = true;  // only what is wholly in the picture can be clicked
      for (const auto& c : tc) {
        const Eigen::Vector2d px = *k.project(cam_pose.to_camera(c));
        whole = whole && px.x() > 4 && px.y() > 4 && px.x() < k.width - 5 && px.y() < k.height - 5;
      }
      if (!whole) continue;
      for (int side = 0; side < 4; ++side) {
        const auto [a, sig_a] = clicked(tc[static_cast<std::size_t>(side)]);
        const auto [b, sig_b] = clicked(tc[static_cast<std::size_t>((side + 1) % 4)]);
        const Length l = caliper.measure(Segment{a, b, sig_a, sig_b});
        const double err = l.length_m / t.size_m - 1;
        worst = std::max(worst, std::abs(err));
        cases.push_back({altitude, err, l.sigma_m / l.length_m});
        EXPECT_LT(std::abs(err), 0.10) << "marker " << t.id << " side " << side << " at "
                                       << altitude << " m: " << l.length_m << " m vs " << t.size_m;
      }
    }
  }
  double sum2 = 0, within_sigma = 0, within_5 = 0;
  for (const auto& c : cases) {
    sum2 += c.relative_error * c.relative_error;
    within_5 += std::abs(c.relative_error) < 0.05 ? 1 : 0;
    within_sigma += std::abs(c.relative_error) <= 2 * c.relative_sigma ? 1 : 0;
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(cases.size()));
  std::printf(
      "caliper on renders: %zu lengths, RMS error %.2f %%, worst %.2f %%, %.0f %% within "
      "2 sigma\n",
      cases.size(), 100 * rms, 100 * worst, 100 * within_sigma / cases.size());
  // Measured: 36 lengths, RMS 2.9 %, 33 of 36 within 5 %, worst 8.1 % (the 0.15 m marker,
  // 30 px a side, with a dark stone against one corner that pulls the corner refinement).
  EXPECT_LT(rms, 0.035);
  EXPECT_GE(within_5 / static_cast<double>(cases.size()), 0.9);
  // The stated uncertainty is honest: most errors fall within two of its sigmas.
  EXPECT_GT(within_sigma / static_cast<double>(cases.size()), 0.8);
}

}  // namespace
}  // namespace scorpion::vehicle::measure
