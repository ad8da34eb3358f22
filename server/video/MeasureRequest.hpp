#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proto/FieldReader.hpp"
#include "vehicle/measure/FrameMeasurer.hpp"

namespace scorpion::server::video {

// The body of POST /api/v1/measure, checked: {camera, ref: {points: [[x,y],[x,y]], length_m},
// targets: [[[x,y],[x,y]], ...], refine?} in the camera's pixels as shown (lens not undone).
// Pure, so every bad field is tested without a server.
struct MeasureRequest {
  static constexpr std::size_t kMaxTargets = 64;
  static constexpr double kMinReferencePx = 5;  // the Caliper's own floor, on the clicks

  std::string camera;
  vehicle::measure::PointPair reference;
  double reference_length_m = 0;
  std::vector<vehicle::measure::PointPair> targets;
  bool refine = true;

  // nullopt with the error naming the field (camera, ref, ref.points, ref.length_m, targets,
  // targets[i], refine) and what to give when the body is not a valid request.
  static std::optional<MeasureRequest> parse(const std::string& body, proto::FieldError& error);
};

}  // namespace scorpion::server::video
