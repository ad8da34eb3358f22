#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "vehicle/allocation/ThrusterLayout.hpp"

namespace scorpion::server {

// The `thrusters` section of the configuration, in output order:
//   [{"name": "T1", "position_m": [0.156, 0.111, 0.085], "axis": [-0.707, 0.707, 0],
//     "reversed": false, "enabled": true}, ...]
// position_m and axis are required (the axis is normalised), name, reversed and enabled are
// optional. The list replaces the built-in vectored 6-DoF layout. Throws std::runtime_error
// naming the origin, the thruster, the field and what is allowed.
vehicle::allocation::ThrusterLayout thruster_layout_from_json(const nlohmann::json& j,
                                                              const std::string& origin);
nlohmann::json thruster_layout_json(const vehicle::allocation::ThrusterLayout& layout);
// The keys of one thruster, for --help-config.
std::string thruster_keys_reference();

}  // namespace scorpion::server
