#include "vehicle/measure/DetectionRanger.hpp"

#include <utility>

namespace scorpion::vehicle::measure {

DetectionRanger::DetectionRanger(const image::CameraIntrinsics& k, KnownSizes sizes,
                                 const SizeRanger::Config& config)
    : k_(k), sizes_(std::move(sizes)), config_(config), ranger_(k, config) {}

void DetectionRanger::annotate(std::vector<image::Detection>& detections, int frame_width,
                               int frame_height) {
  if (sizes_.empty()) return;
  if (frame_width > 0 && frame_height > 0 &&
      (frame_width != ranger_.camera().width || frame_height != ranger_.camera().height)) {
    ranger_ = SizeRanger(k_.scaled_to(frame_width, frame_height), config_);
  }
  for (auto& d : detections) {
    const auto it = sizes_.find(d.cls);
    if (it == sizes_.end()) continue;
    std::optional<SizeRange> r;
    if (d.keypoints.size() == 5) {
      std::array<Eigen::Vector2d, 4> corners;
      for (std::size_t i = 0; i < 4; ++i) {
        corners[i] = {d.keypoints[i + 1][0], d.keypoints[i + 1][1]};
      }
      r = ranger_.from_square(corners, it->second);
    }
    if (!r) {
      const auto& b = d.bbox_px;
      r = ranger_.from_box({b[0], b[1], b[2], b[3]}, it->second);
    }
    d.distance_m = r ? static_cast<float>(r->range_m) : 0.0F;
    d.distance_sigma_m = r ? static_cast<float>(r->sigma_m) : 0.0F;
  }
}

}  // namespace scorpion::vehicle::measure
