#pragma once

#include <string>
#include <system_error>

#include "vehicle/core/Clock.hpp"
#include "vehicle/sensors/I2cDevice.hpp"

namespace scorpion::vehicle::sensors {

// What one configured device turned out to be, in the words `--check-hardware` and
// `scorpion sensors` print: found (with a reading), missing or wrong, and what to do.
struct ProbeResult {
  enum class Status { kFound, kMissing, kWrong };
  std::string name;    // "depth (Bar02)"
  std::string device;  // "/dev/i2c-1 @0x76"
  Status status = Status::kMissing;
  std::string detail;  // the reading when found, else the error
  std::string advice;  // empty when found
  // Readings, NaN when not found.
  double pressure_pa = 0, temperature_c = 0, depth_m = 0;
};

[[nodiscard]] const char* to_string(ProbeResult::Status s);

// Initialises and reads the depth sensor once (a Bar02 or Bar30, told apart by its PROM).
[[nodiscard]] ProbeResult probe_depth_sensor(I2cDevice& device, const core::Clock& clock,
                                             double fluid_density_kg_m3);
// Initialises and reads the hull's BMP388/390 once.
[[nodiscard]] ProbeResult probe_hull_sensor(I2cDevice& device, const core::Clock& clock);
// The result for a bus that could not be opened at all.
[[nodiscard]] ProbeResult bus_missing(std::string name, std::string device, std::error_code ec);

}  // namespace scorpion::vehicle::sensors
