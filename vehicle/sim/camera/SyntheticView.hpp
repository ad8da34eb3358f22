#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/sim/TruthPose.hpp"

namespace scorpion::vehicle::sim::camera {

// One simulated object in a rendered frame: the ground truth the overlays and the vision tests
// compare against (until real detection lands, these are the console's detections).
struct GroundTruthObject {
  std::array<char, 24> cls{};      // "jellyfish", "bottle", "marker_red_T", "cracked_panel", "pipe"
  int id = 0;                      // stable per object in the scene
  std::array<float, 4> bbox_px{};  // x0, y0, x1, y1 in the rendered image
  float distance_m = 0;            // camera to the object's centre
  float visible_fraction = 1;      // of its area, after occlusion by the image border
  // The pipe's axis endpoints (x0, y0, x1, y1) in pixels, unclipped (they may lie outside the
  // image): for the length-measurement tools. has_endpoints is false for other classes.
  std::array<float, 4> endpoints_px{};
  bool has_endpoints = false;
  // A marker's centre, then its plate's corners at local (+x,-y), (+x,+y), (-x,+y), (-x,-y)
  // (x towards the T's bar), in pixels through the lens, the order of the labelled sets:
  // what a caliper test clicks. keypoint_count is 0 for other classes or a corner behind the
  // camera.
  std::array<std::array<float, 2>, 5> keypoints_px{};
  int keypoint_count = 0;
};

// A camera in the simulated world: renders what it sees from the vehicle's true pose.
// Implementations are deterministic for a pose and a time (the texture never flickers).
class SyntheticView {
 public:
  virtual ~SyntheticView() = default;
  [[nodiscard]] virtual const image::CameraIntrinsics& intrinsics() const = 0;
  // Renders into bgr (CV_8UC3, intrinsics' size; reallocated only when the size differs) and
  // lists the objects in view. t_s moves animated things (jellyfish drift, light flicker).
  virtual void render(const sim::TruthPose& pose, double t_s, cv::Mat& bgr,
                      std::vector<GroundTruthObject>& objects) = 0;
  // False while the view shows a stand-in instead of the world (its scene is not ready yet):
  // nothing that needs the world's picture (a photosphere) should use its frames. Any thread.
  [[nodiscard]] virtual bool showing_world() const { return true; }
};

}  // namespace scorpion::vehicle::sim::camera
