#pragma once

#include <Eigen/Core>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/sim/render/CameraMount.hpp"
#include "vehicle/sim/render/RangeTable.hpp"
#include "vehicle/sim/render/WaterModel.hpp"

namespace scorpion::vehicle::sim::render {

// One frame being rendered: the camera's pose, the per-pixel buffers and the light, shared by
// the seabed pass and the object painters. Colours are linear light after exposure, before
// the camera's tone curve. Not an owner: SyntheticCamera owns the buffers.
struct FrameTarget {
  const image::CameraIntrinsics* k = nullptr;
  CameraPose pose;
  // The ideal (lens undone) normalised coordinates x/z, y/z of pixel i's ray, 2 floats per
  // pixel, and the length of (x, y, 1), the same in every pose, so range = ray parameter *
  // ray_norm.
  const float* ray_xy = nullptr;
  const float* ray_norm = nullptr;
  float* colour = nullptr;  // 3 floats per pixel
  float* depth = nullptr;   // range to the nearest opaque surface, m
  const WaterModel* water = nullptr;
  const RangeTable* ranges = nullptr;
  double exposure = 1;
  float veil[3] = {0, 0, 0};  // veiling light at the camera's depth x exposure

  // Unnormalised world direction of pixel i through the lens; its length is ray_norm[i].
  [[nodiscard]] Eigen::Vector3d direction(int i) const {
    const auto j = static_cast<std::size_t>(i) * 2;
    return pose.r_world_cam *
           Eigen::Vector3d(static_cast<double>(ray_xy[j]), static_cast<double>(ray_xy[j + 1]), 1);
  }

  // How bright the water looks along a ray with vertical component `up` (-1 down .. 1 up):
  // the daylight comes from above, so the water below is darker.
  [[nodiscard]] static float veil_factor(double up) { return static_cast<float>(0.8 + 0.4 * up); }

  // Composites radiance j (exposed, linear) seen at range_m through the water over pixel i.
  void paint(int i, const float* j, float alpha, double range_m, float veil_scale) {
    const int r = ranges->index(range_m);
    const float* t = ranges->transmission(r);
    const float* s = ranges->backscatter(r);
    float* c = &colour[static_cast<std::size_t>(i) * 3];
    for (int ch = 0; ch < 3; ++ch) {
      const float seen = j[ch] * t[ch] + veil[ch] * veil_scale * s[ch];
      c[ch] = alpha * seen + (1 - alpha) * c[ch];
    }
  }

  // Radiance of a surface of albedo a at depth d lit by the daylight there, times `shade`.
  void lit(const float* albedo, double depth_m, double shade, float* j) const {
    const Rgb3 e = water->ambient(depth_m);
    for (int ch = 0; ch < 3; ++ch) {
      j[ch] = static_cast<float>(static_cast<double>(albedo[ch]) * e[ch] * exposure * shade);
    }
  }
};

}  // namespace scorpion::vehicle::sim::render
