#pragma once

#include <string>
#include <vector>

#include "vehicle/scenario/ScenarioReport.hpp"
#include "vehicle/scenario/TraceRow.hpp"

namespace scorpion::vehicle::scenario {

// A self-contained SVG of a run: the horizontal trajectory (truth, estimate, setpoint) and
// the errors over time (control and truth horizontal error, depth error, yaw error), with the
// evaluation window shaded. Plain text, no library.
class SvgPlot {
 public:
  static std::string render(const std::vector<TraceRow>& rows, const ScenarioReport& report);
};

}  // namespace scorpion::vehicle::scenario
