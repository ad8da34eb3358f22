#pragma once

#include <nlohmann/json.hpp>

#include "vehicle/measure/FrameMeasurer.hpp"

namespace scorpion::server::video {

// A caliper result as JSON, the one shape POST /api/v1/measure answers and `scorpion measure
// --json` prints: per point the click, the refined and the undistorted position, how it was
// refined and its sigma; per target the length, its sigma and the sigma's parts.
class MeasurementJson {
 public:
  [[nodiscard]] static const char* refinement_name(vehicle::measure::ClickRefiner::Kind k);
  [[nodiscard]] static nlohmann::json point(const vehicle::measure::MeasuredPoint& p);
  // {reference: {a, b, length_m}, plane_distance_m, targets: [{a, b, length_m, sigma_m,
  // sigma_parts_m}]}
  [[nodiscard]] static nlohmann::json measurement(const vehicle::measure::FrameMeasurement& m);
};

}  // namespace scorpion::server::video
