#include "proto/DetectionsMessage.hpp"

namespace scorpion::proto {

namespace {

nlohmann::json points_json(const std::vector<vehicle::image::Detection::Point>& points) {
  auto a = nlohmann::json::array();
  for (const auto& p : points) a.push_back({p[0], p[1]});
  return a;
}

nlohmann::json object_json(const vehicle::image::Detection& d) {
  nlohmann::json o = {{"cls", d.cls},
                      {"id", d.id},
                      {"bbox", {d.bbox_px[0], d.bbox_px[1], d.bbox_px[2], d.bbox_px[3]}},
                      {"distance_m", d.distance_m},
                      {"score", d.score},
                      {"detector", d.detector},
                      {"track_id", d.track_id}};
  if (d.distance_sigma_m > 0) o["distance_sigma_m"] = d.distance_sigma_m;
  if (!d.keypoints.empty()) o["keypoints"] = points_json(d.keypoints);
  if (d.endpoints_px) {
    const auto& e = *d.endpoints_px;
    o["endpoints"] = {e[0], e[1], e[2], e[3]};
  }
  if (!d.polyline.empty()) o["polyline"] = points_json(d.polyline);
  return o;
}

}  // namespace

nlohmann::json detections_message(std::string_view camera, const vehicle::image::FrameInfo& frame,
                                  int width, int height,
                                  const std::vector<vehicle::image::Detection>& detections) {
  auto objects = nlohmann::json::array();
  for (const auto& d : detections) objects.push_back(object_json(d));
  return {{"type", "detections"},
          {"camera", camera},
          {"seq", frame.seq},
          {"t_capture_us", frame.t_capture_utc_us},
          {"t_mono_ns", frame.t_capture_mono_ns},
          {"rtp_ts", frame.rtp_ts()},
          {"width", width},
          {"height", height},
          {"objects", std::move(objects)}};
}

}  // namespace scorpion::proto
