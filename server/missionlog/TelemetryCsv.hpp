#pragma once

#include <string>

#include "vehicle/control/ControlSnapshot.hpp"

namespace scorpion::server::missionlog {

// telemetry.csv of a dive: one row per control-loop snapshot sampled, with both clocks (UTC to
// line the log up with video and other logs, monotonic to difference it), the vehicle's state
// and every thruster's output. Pure; the columns are documented in docs/missionlog.md.
class TelemetryCsv {
 public:
  // The column names for a vehicle of `thrusters` thrusters.
  [[nodiscard]] static std::string header(int thrusters);
  // One row; `thrusters` as in the header (a snapshot with fewer leaves the rest empty).
  static void append_row(std::string& out, const vehicle::control::ControlSnapshot& s,
                         int thrusters);
};

}  // namespace scorpion::server::missionlog
