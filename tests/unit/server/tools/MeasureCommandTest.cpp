// `scorpion measure` on a rendered picture: a 0.30 m reference marker and a 0.40 m target
// through the wide camera's lens, clicked a pixel or so off their corners; the length against
// the scene's truth, the JSON's fields, and the errors by option.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/unit/server/tools/CliRun.hpp"
#include "tests/unit/vehicle/measure/SquareMarker.hpp"
#include "vehicle/calibration/CalibrationFile.hpp"
#include "vehicle/sim/render/CameraMount.hpp"
#include "vehicle/sim/render/PreparedScene.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

using namespace scorpion::server::tools::testing;
namespace render = scorpion::vehicle::sim::render;
namespace fs = std::filesystem;

namespace {

using scorpion::vehicle::measure::testing::square_marker;

// The picture's pixel of a marker's corner (+x, +y in its own frame, then turned).
struct Rendered {
  std::string image, calib;
  Eigen::Vector2d ref_a, ref_b, target_a, target_b;
};

Rendered render_scene(const fs::path& dir) {
  const render::Marker ref = square_marker(1, 0.0, 0.0, 0.30, 0.2);
  const render::Marker target = square_marker(2, 0.45, -0.6, 0.40, 0.1);
  render::Scene scene;
  scene.seabed_depth_m = 5.0;
  scene.water.turbidity = 0.5;
  scene.objects.emplace_back(ref);
  scene.objects.emplace_back(target);
  auto cam = render::SyntheticCamera::wide(std::make_shared<const render::PreparedScene>(scene));
  render::CameraPose want;
  want.position_ned = {0, 0, 5.0 - 1.4};
  want.r_world_cam.col(0) = Eigen::Vector3d::UnitY();
  want.r_world_cam.col(1) = -Eigen::Vector3d::UnitX();
  want.r_world_cam.col(2) = Eigen::Vector3d::UnitZ();
  const auto pose = cam->mount().vehicle_pose(want);
  cv::Mat bgr;
  std::vector<scorpion::vehicle::sim::camera::GroundTruthObject> objects;
  cam->render(pose, 0, bgr, objects);
  const auto cam_pose = *cam->mount().camera_pose(pose);
  const auto corner = [&](const render::Marker& m, double sx, double sy) {
    const double h = m.size_m / 2, c = std::cos(m.yaw_rad), s = std::sin(m.yaw_rad);
    const Eigen::Vector3d w(m.centre_ne.x() + c * sx * h - s * sy * h,
                            m.centre_ne.y() + s * sx * h + c * sy * h, 5.0 - 0.002);
    return *cam->intrinsics().project(cam_pose.to_camera(w));
  };
  Rendered r;
  r.image = (dir / "frame.png").string();
  r.calib = (dir / "wide.yml").string();
  cv::imwrite(r.image, bgr);
  scorpion::vehicle::calibration::CalibrationResult cal;
  cal.intrinsics = cam->intrinsics();
  std::string why;
  EXPECT_TRUE(scorpion::vehicle::calibration::CalibrationFile::save(r.calib, cal, why)) << why;
  r.ref_a = corner(ref, 1, 1);
  r.ref_b = corner(ref, -1, 1);
  r.target_a = corner(target, 1, -1);
  r.target_b = corner(target, -1, -1);
  return r;
}

std::string join(std::initializer_list<double> v) {
  std::string s;
  for (const double x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

}  // namespace

TEST(MeasureCommand, MeasuresARenderedMarkerToAPercent) {
  const TempDir dir("scorpion_measure");
  const Rendered r = render_scene(dir.path);
  // Clicked a pixel or so off each corner.
  const std::string ref =
      join({r.ref_a.x() + 1.1, r.ref_a.y() - 0.8, r.ref_b.x() - 0.9, r.ref_b.y() + 1.2, 0.30});
  const std::string pts = join(
      {r.target_a.x() - 1.3, r.target_a.y() + 0.6, r.target_b.x() + 0.7, r.target_b.y() - 1.0});
  const auto run = cli(
      {"measure", "--image", r.image, "--calib", r.calib, "--ref", ref, "--points", pts, "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["targets"].size(), 1u);
  const auto& t = j["targets"][0];
  EXPECT_NEAR(t["length_m"].get<double>(), 0.40, 0.004) << run.out;
  EXPECT_NEAR(j["plane_distance_m"].get<double>(), 1.4, 0.015);
  EXPECT_EQ(t["a"]["refinement"], "corner");
  EXPECT_NEAR(t["a"]["refined"][0].get<double>(), r.target_a.x(), 0.3);
  EXPECT_GT(t["sigma_m"].get<double>(), 0);
  EXPECT_GT(t["sigma_parts_m"]["obliquity"].get<double>(), 0);
  // Without refinement the clicks stand as given: the length is further off.
  const auto raw = cli({"measure", "--image", r.image, "--calib", r.calib, "--ref", ref, "--points",
                        pts, "--json", "--no-refine"});
  ASSERT_EQ(raw.code, 0) << raw.err;
  const auto jr = nlohmann::json::parse(raw.out);
  EXPECT_EQ(jr["targets"][0]["a"]["refinement"], "none");
  EXPECT_GT(std::abs(jr["targets"][0]["length_m"].get<double>() - 0.40),
            std::abs(t["length_m"].get<double>() - 0.40));
  // The text form.
  const auto text =
      cli({"measure", "--image", r.image, "--calib", r.calib, "--ref", ref, "--points", pts});
  ASSERT_EQ(text.code, 0) << text.err;
  const auto at = text.out.find("target 1: ");
  ASSERT_NE(at, std::string::npos) << text.out;
  EXPECT_NEAR(std::stod(text.out.substr(at + 10)), 0.40, 0.004) << text.out;
  EXPECT_NE(text.out.find("m +- "), std::string::npos) << text.out;
}

TEST(MeasureCommand, NamesTheBadOption) {
  const TempDir dir("scorpion_measure_bad");
  const Rendered r = render_scene(dir.path);
  const auto bad = [&](std::vector<std::string> args, const std::string& needle, int code) {
    args.insert(args.begin(), "measure");
    const auto run = cli(args);
    EXPECT_EQ(run.code, code) << run.err;
    EXPECT_NE(run.err.find(needle), std::string::npos) << run.err;
  };
  const std::string ref = join({r.ref_a.x(), r.ref_a.y(), r.ref_b.x(), r.ref_b.y(), 0.30});
  bad({"--image", r.image, "--calib", r.calib, "--ref", "1,2,3,0.3", "--points", "1,2,3,4"},
      "--ref", 2);
  bad({"--image", r.image, "--calib", r.calib, "--ref", "10,20,30,40,-1", "--points", "1,2,3,4"},
      "--ref", 2);
  bad({"--image", r.image, "--calib", r.calib, "--ref", ref, "--points", "1,2,3"}, "--points", 2);
  bad({"--image", r.image, "--calib", r.calib, "--ref", ref, "--points", "1,2,3,x"}, "--points", 2);
  bad({"--image", r.image, "--calib", r.calib, "--ref", ref, "--points", "1,2,3000,4"},
      "outside the 640x360 picture", 2);
  bad({"--image", r.image, "--calib", r.calib, "--ref", "100,100,101,101,0.3", "--points",
       "1,2,3,4"},
      "under 5 px", 2);
  bad({"--image", (dir.path / "none.png").string(), "--calib", r.calib, "--ref", ref, "--points",
       "1,2,3,4"},
      "--image", 3);
  bad({"--image", r.image, "--calib", (dir.path / "none.yml").string(), "--ref", ref, "--points",
       "1,2,3,4"},
      "--calib", 3);
  bad({"--image", r.image, "--ref", ref, "--points", "1,2,3,4"}, "--calib", 2);
}
