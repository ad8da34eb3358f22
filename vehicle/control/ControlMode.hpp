#pragma once

#include <optional>
#include <string_view>

namespace scorpion::vehicle::control {

// station_keep needs a position source (the navigation estimate valid).
enum class ControlMode {
  kManual,
  kStabilize,
  kDepthHold,
  kStationKeep,
  kConstantThrust,     // stick x gain x axis capacity, roll and pitch kept level
  kIncrementalThrust,  // the stick sets the rate of a held thrust, roll and pitch kept level
};

std::string_view to_string(ControlMode m);
std::optional<ControlMode> control_mode_from_string(std::string_view s);

}  // namespace scorpion::vehicle::control
