#pragma once

#include <optional>
#include <string_view>

namespace scorpion::vehicle::control {

enum class ControlMode { kManual, kStabilize, kDepthHold };

std::string_view to_string(ControlMode m);
std::optional<ControlMode> control_mode_from_string(std::string_view s);

}  // namespace scorpion::vehicle::control
