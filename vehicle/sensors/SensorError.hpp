#pragma once

#include <system_error>

namespace scorpion::vehicle::sensors {

// What can go wrong with a sensor beyond the bus itself (bus errors stay system errors).
enum class SensorError {
  kCrcMismatch = 1,  // the PROM's CRC does not match: a bad part or a bus that corrupts bytes
  kUnknownModel,     // the calibration says it is a part we do not know
  kWrongChipId,      // something else answers at this address
  kNotReady,         // a conversion did not finish in its datasheet time
  kNotInitialised,   // read before a successful init
};

[[nodiscard]] const std::error_category& sensor_category();
[[nodiscard]] inline std::error_code make_error_code(SensorError e) {
  return {static_cast<int>(e), sensor_category()};
}

}  // namespace scorpion::vehicle::sensors

template <>
struct std::is_error_code_enum<scorpion::vehicle::sensors::SensorError> : std::true_type {};
