#include "vehicle/perception/TruthDetector.hpp"

#include <cstring>
#include <stdexcept>
#include <utility>

namespace scorpion::vehicle::perception {

TruthDetector::TruthDetector(std::shared_ptr<TruthSource> source) : source_(std::move(source)) {
  if (!source_) {
    throw std::invalid_argument(
        "TruthDetector needs a ground-truth source: give it the synthetic feed's truth log");
  }
}

std::error_code TruthDetector::detect(const image::Frame& frame,
                                      std::vector<image::Detection>& out) {
  if (!source_->objects_for(frame.info.pts_ns, objects_)) {
    return std::make_error_code(std::errc::no_message_available);
  }
  for (const auto& o : objects_) out.push_back(to_detection(o));
  return {};
}

image::Detection TruthDetector::to_detection(const sim::camera::GroundTruthObject& o) {
  image::Detection d;
  d.detector = kName;
  d.cls = std::string(o.cls.data(), strnlen(o.cls.data(), o.cls.size()));
  d.id = o.id;
  d.bbox_px = o.bbox_px;
  d.distance_m = o.distance_m;
  d.score = 1;
  if (o.has_endpoints) d.endpoints_px = o.endpoints_px;
  d.keypoints.assign(o.keypoints_px.begin(), o.keypoints_px.begin() + o.keypoint_count);
  return d;
}

}  // namespace scorpion::vehicle::perception
