#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace scorpion::vehicle::sim {

// What the built-in simulator is started with (plain data, kept apart from the live
// SimBackend, as mavlink-router keeps endpoint configuration apart from endpoints). The
// defaults are scorpiond's: a shallow tank (seabed at 5 m) with the vehicle at 2 m, where the
// synthetic cameras see the seabed; scripted dives and tests that want open water say so.
// It is the `sim` section of scorpiond's configuration as it is.
struct SimConfig {
  std::string hydro_preset = "von_benzon_2022";  // see HydroParams::preset_names()
  std::uint64_t seed = 1;                        // sensor noise and gusts; same seed -> same run
  double initial_depth_m = 2.0;                  // CO depth at start, level, at rest
  double initial_heading_rad = 0;
  std::array<double, 3> current_ned{0, 0, 0};  // steady water current, m/s
  // Gusts on north and east: first-order Gauss-Markov, clipped (0 sigma = none).
  double gust_sigma_m_s = 0;
  double gust_time_s = 5;
  double gust_clip_m_s = 0.1;
  double bus_voltage_v = 12.0;  // supply behind the source resistance
  double source_resistance_ohm = 0.02;
  double step_s = 0.001;               // physics step, independent of the control rate
  double seabed_depth_m = 5;           // flat seabed: physics contact and the cameras' scene
  std::string sensor_profile = "dvl";  // see sensor_profile_names()
  // What the seabed looks like to the cameras: "textured" (sand, ripples, stones) or "bare"
  // (featureless silt, nothing on it).
  std::string seabed = "textured";
  std::array<double, 3> usbl_bias_ned{0, 0, 0};  // m, a fixed USBL calibration error

  // Throws std::invalid_argument naming the field, the value and what is allowed.
  void validate() const;
  [[nodiscard]] std::int64_t step_ns() const;
};

}  // namespace scorpion::vehicle::sim
