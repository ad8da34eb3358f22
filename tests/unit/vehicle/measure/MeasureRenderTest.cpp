// The caliper on the simulator's pictures: markers of known size on the seabed seen through
// the wide camera's true lens, clicked with a pixel of noise, refined and measured against a
// 0.30 m reference marker. The test is the length benchmark: its figures are in
// docs/measurement.md and docs/benchmarks.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/unit/vehicle/measure/SquareMarker.hpp"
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
  return testing::square_marker(id, north, east, size, yaw);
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
  double relative_error;
  double relative_sigma;
  double span_px;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

// The target: lengths within 1 % for objects at 1-2 m, over many cases. Three seeded
// layouts (seabed, where the targets lie and how they are turned), each seen straight down
// from 1.0, 1.5 and 2.0 m; a 0.30 m reference marker near the middle, square markers of
// 0.15-0.40 m out towards the edges and corners of the picture, where the barrel is
// strongest; every corner clicked with 1 px of Gaussian noise and refined. The 95th
// percentile within 1 %, every length of 40 px or more within 1 %, shorter ones within 3 %,
// and the stated uncertainty honest (nine in ten errors within two of its sigmas).
TEST(MeasureOnRenders, MarkerSidesThroughTheWideLens) {
  std::vector<Case> cases;
  double worst_model = 0;
  for (const std::uint32_t seed : {1U, 2U, 3U}) {
    std::mt19937 layout(seed);
    std::uniform_real_distribution<double> turn(-0.8, 0.8), jitter(-0.08, 0.08);
    const render::Marker ref = square(1, jitter(layout), jitter(layout), 0.30, turn(layout));
    // Four targets, one per quadrant, at 0.45-1.0 m from the middle.
    std::vector<render::Marker> targets;
    const double sizes[] = {0.20, 0.25, 0.40, 0.15};
    std::uniform_real_distribution<double> out(0.45, 0.95);
    for (int q = 0; q < 4; ++q) {
      const double n = (q % 2 == 0 ? 1 : -1) * out(layout) * 0.6;
      const double e = (q < 2 ? 1 : -1) * out(layout);
      targets.push_back(square(2 + q, n, e, sizes[q], turn(layout)));
    }
    render::Scene scene;
    scene.seabed_depth_m = kSeabed;
    scene.seabed_seed = seed;
    scene.water.turbidity = 0.5;
    scene.objects.emplace_back(ref);
    for (const auto& t : targets) scene.objects.emplace_back(t);
    const auto prepared = std::make_shared<const render::PreparedScene>(scene);
    auto cam = render::SyntheticCamera::wide(prepared);
    const auto& k = cam->intrinsics();
    const ClickRefiner refiner;
    std::mt19937 rng(seed * 7);
    std::normal_distribution<double> click(0.0, 1.0);
    for (const double altitude : {1.0, 1.5, 2.0}) {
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
        cv::imwrite(std::string(dump) + "/measure-" + std::to_string(seed) + "-" +
                        std::to_string(altitude) + ".png",
                    bgr);
      }
      auto clicked = [&](const Eigen::Vector3d& world) {
        const Eigen::Vector2d truth = *k.project(cam_pose.to_camera(world));
        const cv::Point2d noisy(truth.x() + click(rng), truth.y() + click(rng));
        const auto r = refiner.refine(bgr, noisy);
        if (std::getenv("SCORPION_MEASURE_LOG")) {
          std::printf("click at %.1f,%.1f: %.2f px off, refined %.2f px off, sigma %.2f\n",
                      truth.x(), truth.y(), std::hypot(noisy.x - truth.x(), noisy.y - truth.y()),
                      std::hypot(r.point.x - truth.x(), r.point.y - truth.y()), r.sigma_px);
        }
        return std::pair{Eigen::Vector2d(r.point.x, r.point.y), r.sigma_px};
      };
      const auto rc = corners(ref);
      const auto [ra, sa] = clicked(rc[0]);
      const auto [rb, sb] = clicked(rc[1]);
      const Caliper caliper(k, Segment{ra, rb, sa, sb}, ref.size_m, 5);
      // The model itself (undistortion, the scale at the plane) on the true corners.
      const auto truth_px = [&](const Eigen::Vector3d& w) {
        return *k.project(cam_pose.to_camera(w));
      };
      const Caliper exact(k, Segment{truth_px(rc[0]), truth_px(rc[1])}, ref.size_m, 5);
      EXPECT_NEAR(caliper.plane_distance_m(), altitude, 0.01 * altitude);
      for (const auto& t : targets) {
        const auto tc = corners(t);
        bool whole = true;  // only what is wholly in the picture (with room to refine) counts
        for (const auto& c : tc) {
          const Eigen::Vector2d px = *k.project(cam_pose.to_camera(c));
          whole = whole && px.x() > 30 && px.y() > 30 && px.x() < k.width - 31 &&
                  px.y() < k.height - 31;
        }
        if (!whole) continue;
        for (int side = 0; side < 4; ++side) {
          const auto [a, sig_a] = clicked(tc[static_cast<std::size_t>(side)]);
          const auto [b, sig_b] = clicked(tc[static_cast<std::size_t>((side + 1) % 4)]);
          const Length l = caliper.measure(Segment{a, b, sig_a, sig_b});
          const double model =
              exact.measure(Segment{truth_px(tc[static_cast<std::size_t>(side)]),
                                    truth_px(tc[static_cast<std::size_t>((side + 1) % 4)])})
                      .length_m /
                  t.size_m -
              1;
          worst_model = std::max(worst_model, std::abs(model));
          const double err = l.length_m / t.size_m - 1;
          const double span_px =
              (*k.project(cam_pose.to_camera(tc[static_cast<std::size_t>(side)])) -
               *k.project(cam_pose.to_camera(tc[static_cast<std::size_t>((side + 1) % 4)])))
                  .norm();
          cases.push_back({err, l.sigma_m / l.length_m, span_px});
          // A corner is found to about 0.1 px (0.35 px at worst): 1 % of a length of 40 px
          // or more; a shorter one (the 0.15 m marker from 1.5 m up) gets to 3 %.
          EXPECT_LT(std::abs(err), span_px >= 40 ? 0.01 : 0.03)
              << "seed " << seed << " marker " << t.id << " side " << side << " at " << altitude
              << " m (" << span_px << " px): " << l.length_m << " m vs " << t.size_m;
        }
      }
    }
  }
  ASSERT_GE(cases.size(), 60U);
  std::vector<double> errs;
  double within_sigma = 0, short_ones = 0, short_within_1 = 0;
  for (const auto& c : cases) {
    errs.push_back(std::abs(c.relative_error));
    if (c.span_px < 40) {
      ++short_ones;
      short_within_1 += std::abs(c.relative_error) <= 0.01 ? 1 : 0;
    }
    within_sigma += std::abs(c.relative_error) <= 2 * c.relative_sigma ? 1 : 0;
  }
  const double p50 = percentile(errs, 0.5), p95 = percentile(errs, 0.95);
  const double worst = percentile(errs, 1.0);
  std::printf(
      "caliper on renders: %zu lengths, |error| p50 %.2f %%, p95 %.2f %%, max %.2f %%, %.0f %% "
      "within 2 sigma; under 40 px: %.0f, %.0f of them within 1 %%\n",
      cases.size(), 100 * p50, 100 * p95, 100 * worst,
      100 * within_sigma / static_cast<double>(cases.size()), short_ones, short_within_1);
  std::printf("the model on the true corners: worst %.4f %%\n", 100 * worst_model);
  EXPECT_LT(worst_model, 1e-3);
  EXPECT_LE(p95, 0.01);
  EXPECT_LT(worst, 0.03);
  EXPECT_GT(within_sigma / static_cast<double>(cases.size()), 0.9);
}

}  // namespace
}  // namespace scorpion::vehicle::measure
