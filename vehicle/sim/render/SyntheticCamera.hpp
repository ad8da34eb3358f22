#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "vehicle/sim/camera/SyntheticView.hpp"
#include "vehicle/sim/render/CameraMount.hpp"
#include "vehicle/sim/render/FrameTarget.hpp"
#include "vehicle/sim/render/OrientedBox.hpp"
#include "vehicle/sim/render/PreparedScene.hpp"

namespace scorpion::vehicle::sim::render {

// A camera on the hull (square pixels, a Brown-Conrady lens) that ray casts a PreparedScene: the
// seabed plane (one divide per pixel on precomputed rays), the decals on it, the solids and the
// jellyfish over their projected rectangles only, then the Akkaynak-Treibitz water through a range
// table and a tone curve. No allocation per frame once the first frame has sized the buffers. One
// camera per thread (it owns its buffers); the scene is shared.
class SyntheticCamera final : public camera::SyntheticView {
 public:
  SyntheticCamera(std::shared_ptr<const PreparedScene> scene, const image::CameraIntrinsics& k,
                  CameraMount mount);

  // The cameras of the vehicle (see CameraMount::front / wide for where and why).
  static std::unique_ptr<SyntheticCamera> front(std::shared_ptr<const PreparedScene> scene,
                                                int width = 640, int height = 360);
  static std::unique_ptr<SyntheticCamera> wide(std::shared_ptr<const PreparedScene> scene,
                                               int width = 640, int height = 360);
  // The down-looking camera of visual station keeping (CameraMount::down).
  static std::unique_ptr<SyntheticCamera> down(std::shared_ptr<const PreparedScene> scene,
                                               int width = 160, int height = 90);

  [[nodiscard]] const image::CameraIntrinsics& intrinsics() const override { return k_; }
  [[nodiscard]] const CameraMount& mount() const { return mount_; }
  [[nodiscard]] const PreparedScene& scene() const { return *scene_; }

  // A pose that is not finite, has a broken quaternion or puts the camera at or below the
  // seabed renders open water and lists nothing.
  void render(const sim::TruthPose& pose, double t_s, cv::Mat& bgr,
              std::vector<camera::GroundTruthObject>& objects) override;

 private:
  struct Instance {
    std::size_t index = 0;  // into scene().objects
    OrientedBox box;
    double distance_m = 0;
    ScreenRect rect;                               // clipped to the image
    std::size_t first_point = 0, point_count = 0;  // its outline in points_
  };

  void place_objects(double t_s);
  void set_white_balance();
  void render_water_only(const CameraPose& pose, double depth_m);
  void render_seabed_and_water();
  void paint_objects(double t_s);
  void list_objects(std::vector<camera::GroundTruthObject>& objects) const;
  void tone_map(cv::Mat& bgr) const;

  std::shared_ptr<const PreparedScene> scene_;
  image::CameraIntrinsics k_;
  CameraMount mount_;
  std::vector<float> ray_xy_;       // ideal normalised x/z, y/z of each pixel's ray (lens undone)
  std::vector<float> ray_norm_;     // |(x, y, 1)| per pixel
  std::vector<float> pixel_scale_;  // a pixel's footprint in pinhole pixels (1 without a lens)
  std::vector<float> vignette_;     // lens falloff per pixel
  std::vector<float> colour_;
  std::vector<float> depth_;
  std::vector<std::uint8_t> tone_;  // linear 0..1 in kToneSteps -> 8-bit gamma-encoded
  std::vector<Instance> instances_;
  std::vector<Eigen::Vector3d> points_;  // outlines of this frame's objects
  float white_balance_[3] = {1, 1, 1};
  FrameTarget frame_;
};

}  // namespace scorpion::vehicle::sim::render
