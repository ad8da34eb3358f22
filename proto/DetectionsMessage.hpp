#pragma once

#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "vehicle/image/Detection.hpp"
#include "vehicle/image/FrameInfo.hpp"

namespace scorpion::proto {

// The WebSocket `detections` message (schemas/detections.json): what one camera frame shows,
// tagged with that frame so clients draw it over the same MJPEG part or WebRTC frame.
// width, height: the frame the boxes refer to. Per object: cls, id, bbox, distance_m, score,
// detector, track_id, distance_sigma_m when distance_m is an estimate (a class of known size),
// and keypoints, endpoints, polyline only when the detector gave them.
nlohmann::json detections_message(std::string_view camera, const vehicle::image::FrameInfo& frame,
                                  int width, int height,
                                  const std::vector<vehicle::image::Detection>& detections);

}  // namespace scorpion::proto
