#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace scorpion::vehicle::sim {

// What the built-in simulator is started with (plain data, kept apart from the live
// SimBackend, as mavlink-router keeps endpoint configuration apart from endpoints).
struct SimConfig {
  std::string hydro_preset = "von_benzon_2022";  // see HydroParams::preset_names()
  std::uint64_t seed = 1;                        // sensor noise; same seed -> same run
  double initial_depth_m = 1.0;                  // CO depth at start, level, at rest
  std::array<double, 3> current_ned{0, 0, 0};    // steady water current, m/s
  double bus_voltage_v = 12.0;                   // supply behind the source resistance
  double source_resistance_ohm = 0.02;
  double step_s = 0.001;  // physics step, independent of the control rate
  double seabed_depth_m = 30;
  bool position_source = true;  // report position/velocity (simulator truth with noise)

  // Throws std::invalid_argument naming the field, the value and what is allowed.
  void validate() const;
  [[nodiscard]] std::int64_t step_ns() const;
};

}  // namespace scorpion::vehicle::sim
