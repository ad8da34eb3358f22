#pragma once

#include <optional>
#include <string_view>

namespace scorpion::vehicle::control {

// station_keep needs a position source (the navigation estimate valid).
enum class ControlMode { kManual, kStabilize, kDepthHold, kStationKeep };

std::string_view to_string(ControlMode m);
std::optional<ControlMode> control_mode_from_string(std::string_view s);

}  // namespace scorpion::vehicle::control
