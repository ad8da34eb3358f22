#pragma once

#include <iosfwd>
#include <vector>

#include "vehicle/scenario/TraceRow.hpp"

namespace scorpion::vehicle::scenario {

// The trace as CSV: a header row, SI units in the column names, one row per sample.
class TraceWriter {
 public:
  static void write(std::ostream& out, const std::vector<TraceRow>& rows);
};

}  // namespace scorpion::vehicle::scenario
