// Wall-clock (thread CPU) cost of the visual odometry per down-camera frame at 160 x 90 and
// 320 x 180, and of rendering that frame, over 600 frames of a slow drift with the hull rocking
// over the default scene's seabed: median and p99. A benchmark, not a test.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <time.h>

#include "vehicle/nav/VisualOdometry.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

using namespace scorpion::vehicle;

namespace {

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

Eigen::Quaterniond attitude_at(double t) {
  return Eigen::AngleAxisd(0.03 * std::sin(0.2 * t), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(0.03 * std::cos(0.9 * t), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(0.03 * std::sin(1.3 * t), Eigen::Vector3d::UnitX());
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

void bench(const std::shared_ptr<const sim::render::PreparedScene>& scene, int w, int h) {
  auto cam = sim::render::SyntheticCamera::down(scene, w, h);
  nav::VisualOdometry vo(cam->intrinsics(), cam->mount().r_body_cam(), cam->mount().offset_body_m);
  std::vector<sim::camera::GroundTruthObject> objects;
  std::vector<double> render_ms, vo_ms;
  cv::Mat frame;
  int trusted = 0, keyframes = 0;
  double last_error = 0;
  for (int i = 0; i < 600; ++i) {
    const double t = 0.1 * i;
    const Eigen::Quaterniond q = attitude_at(t);
    sim::TruthPose p;
    p.position_ned = {0.02 * t, 0.01 * t, 3.0};
    p.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
    const double r0 = thread_cpu_ms();
    cam->render(p, t, frame, objects);
    const double r1 = thread_cpu_ms();
    const auto r = vo.add_frame(frame, q, 2.0);
    const double r2 = thread_cpu_ms();
    render_ms.push_back(r1 - r0);
    vo_ms.push_back(r2 - r1);
    trusted += r.trusted() ? 1 : 0;
    keyframes += r.new_keyframe ? 1 : 0;
    last_error = (r.position_ne - Eigen::Vector2d(0.02 * t, 0.01 * t)).norm();
  }
  std::printf(
      "%4d x %-4d odometry median %.3f ms p99 %.3f ms | render median %.3f ms p99 %.3f "
      "ms | %d/600 trusted, %d keyframes, error after 1.34 m: %.4f m\n",
      w, h, percentile(vo_ms, 0.5), percentile(vo_ms, 0.99), percentile(render_ms, 0.5),
      percentile(render_ms, 0.99), trusted, keyframes, last_error);
}

}  // namespace

int main() {
  const auto scene =
      std::make_shared<const sim::render::PreparedScene>(sim::render::Scene::default_scene());
  bench(scene, 160, 90);
  bench(scene, 320, 180);
  return 0;
}
