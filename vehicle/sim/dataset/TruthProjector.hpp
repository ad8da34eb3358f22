#pragma once

#include <array>
#include <vector>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/sim/render/CameraMount.hpp"
#include "vehicle/sim/render/Scene.hpp"

namespace scorpion::vehicle::sim::dataset {

// The geometry the renderer's per-frame truth does not carry, projected into the image from
// the scene and the camera's pose: the crack polylines of a panel and a marker's keypoints.
// Pure: a projection through the camera's lens of points on the seabed (or the panel's top).
class TruthProjector {
 public:
  using Point = std::array<float, 2>;  // x, y px

  TruthProjector(const image::CameraIntrinsics& k, const render::CameraPose& pose,
                 double seabed_depth_m)
      : k_(k), pose_(pose), seabed_m_(seabed_depth_m) {}

  // One polyline per crack (points behind the camera dropped; a crack may leave the image).
  [[nodiscard]] std::vector<std::vector<Point>> cracks(const render::CrackedPanel& p) const;
  // The marker's centre, then its plate's corners at local (+x,-y), (+x,+y), (-x,+y), (-x,-y)
  // (x towards the T's bar); empty when any is behind the camera.
  [[nodiscard]] std::vector<Point> keypoints(const render::Marker& m) const;

 private:
  [[nodiscard]] bool project(double north, double east, double down, Point& out) const;

  image::CameraIntrinsics k_;
  render::CameraPose pose_;
  double seabed_m_;
};

}  // namespace scorpion::vehicle::sim::dataset
