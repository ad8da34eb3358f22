#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "vehicle/control/ControlLoopConfig.hpp"

namespace scorpion::server::alerts {

// The `alerts` config section: the supervisor's thresholds (vehicle/safety) and the optional
// automatic responses, which live in the control loop's configuration. Throws
// std::runtime_error naming the file, the key, the value and what is allowed.
void apply_alerts_section(const nlohmann::json& body, vehicle::control::ControlLoopConfig& cfg,
                          const std::string& origin);
[[nodiscard]] nlohmann::json alerts_section_json(const vehicle::control::ControlLoopConfig& cfg);
// The section's keys for --help-config.
[[nodiscard]] std::string alerts_keys_reference();

}  // namespace scorpion::server::alerts
