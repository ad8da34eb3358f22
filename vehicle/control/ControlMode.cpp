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
    case ControlMode::kConstantThrust:
      return "constant_thrust";
    case ControlMode::kIncrementalThrust:
      return "incremental_thrust";
  }
  return "manual";
}

std::optional<ControlMode> control_mode_from_string(std::string_view s) {
  if (s == "manual") return ControlMode::kManual;
  if (s == "stabilize") return ControlMode::kStabilize;
  if (s == "depth_hold") return ControlMode::kDepthHold;
  if (s == "station_keep") return ControlMode::kStationKeep;
  if (s == "constant_thrust") return ControlMode::kConstantThrust;
  if (s == "incremental_thrust") return ControlMode::kIncrementalThrust;
  return std::nullopt;
}

}  // namespace scorpion::vehicle::control
