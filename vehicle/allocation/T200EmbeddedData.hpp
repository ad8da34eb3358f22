#pragma once

#include <span>
#include <string_view>

namespace scorpion::vehicle::allocation::detail {

// One Blue Robotics T200 CSV sheet, compiled into the binary (see EmbedT200Tables.cmake).
struct EmbeddedT200Csv {
  double volts;
  std::string_view name;
  std::string_view text;
};

// The embedded sheets, in increasing voltage.
std::span<const EmbeddedT200Csv> embedded_t200_tables();

}  // namespace scorpion::vehicle::allocation::detail
