#include "vehicle/control/ControlMode.hpp"

namespace scorpion::vehicle::control {

std::string_view to_string(ControlMode m) {
  switch (m) {
    case ControlMode::kManual:
      return "manual";
    case ControlMode::kStabilize:
      return "stabilize";
    case ControlMode::kDepthHold:
      return "depth_hold";
    case ControlMode::kStationKeep:
      return "station_keep";
  }
  return "manual";
}

std::optional<ControlMode> control_mode_from_string(std::string_view s) {
  if (s == "manual") return ControlMode::kManual;
  if (s == "stabilize") return ControlMode::kStabilize;
  if (s == "depth_hold") return ControlMode::kDepthHold;
  if (s == "station_keep") return ControlMode::kStationKeep;
  return std::nullopt;
}

}  // namespace scorpion::vehicle::control
