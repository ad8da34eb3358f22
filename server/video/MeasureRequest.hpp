#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proto/FieldReader.hpp"
#include "vehicle/measure/FrameMeasurer.hpp"

namespace scorpion::server::video {

// The body of POST /api/v1/measure, checked: {camera, ref: {points: [[x,y],[x,y]], length_m},
// targets: [[[x,y],[x,y]], ...], refine?, frame_seq?} in the camera's pixels as shown (lens not
// undone); frame_seq names the frame to measure on (one the user froze), else the newest.
// Pure, so every bad field is tested without a server.
struct MeasureRequest {
  static constexpr std::size_t kMaxTargets = 64;
  static constexpr double kMinReferencePx = 5;  // the Caliper's own floor, on the clicks

  std::string camera;
  vehicle::measure::PointPair reference;
  double reference_length_m = 0;
  std::vector<vehicle::measure::PointPair> targets;
  bool refine = true;
  std::optional<std::uint64_t> frame_seq;  // the frame shown (FrameRing), else the newest

  // nullopt with the error naming the field (camera, ref, ref.points, ref.length_m, targets,
  // targets[i], refine, frame_seq) and what to give when the body is not a valid request.
  static std::optional<MeasureRequest> parse(const std::string& body, proto::FieldError& error);
};

}  // namespace scorpion::server::video
