#pragma once

#include <memory>

#include "vehicle/sim/camera/ScenePreparation.hpp"
#include "vehicle/sim/camera/SyntheticView.hpp"
#include "vehicle/sim/render/CameraMount.hpp"
#include "vehicle/sim/render/PreparedScene.hpp"
#include "vehicle/sim/render/SyntheticCamera.hpp"

namespace scorpion::vehicle::sim::camera {

// A synthetic camera whose scene is still being prepared on another thread (the seabed
// texture takes a second or more): until it is ready, frames are plain water with a note, so
// the stream, its watchdog and scorpiond's start-up never wait for the texture.
class DeferredSyntheticView final : public vehicle::sim::camera::SyntheticView {
 public:
  DeferredSyntheticView(std::shared_ptr<const ScenePreparation> scene,
                        const vehicle::image::CameraIntrinsics& k,
                        vehicle::sim::render::CameraMount mount);

  [[nodiscard]] const vehicle::image::CameraIntrinsics& intrinsics() const override { return k_; }
  void render(const vehicle::sim::TruthPose& pose, double t_s, cv::Mat& bgr,
              std::vector<vehicle::sim::camera::GroundTruthObject>& objects) override;
  [[nodiscard]] bool showing_world() const override { return scene_->ready() != nullptr; }

 private:
  std::shared_ptr<const ScenePreparation> scene_;
  vehicle::image::CameraIntrinsics k_;
  vehicle::sim::render::CameraMount mount_;
  std::unique_ptr<vehicle::sim::render::SyntheticCamera> camera_;
};

}  // namespace scorpion::vehicle::sim::camera
