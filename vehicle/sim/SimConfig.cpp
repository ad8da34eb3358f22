#include "vehicle/sim/SimConfig.hpp"

#include <cmath>
#include <stdexcept>

#include "vehicle/sim/CurrentModel.hpp"
#include "vehicle/sim/HydroParams.hpp"
#include "vehicle/sim/SensorProfiles.hpp"

namespace scorpion::vehicle::sim {

namespace {

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) {
    throw std::invalid_argument("simulator config: " + field + " = " + std::to_string(value) +
                                " is not allowed (" + allowed + ")");
  }
}

}  // namespace

void SimConfig::validate() const {
  bool known = false;
  std::string names;
  for (const auto& n : HydroParams::preset_names()) {
    known = known || n == hydro_preset;
    names += (names.empty() ? "" : ", ") + n;
  }
  if (!known) {
    throw std::invalid_argument("simulator config: hydro_preset = '" + hydro_preset +
                                "' is not allowed (one of: " + names + ")");
  }
  require(std::isfinite(seabed_depth_m) && seabed_depth_m >= 1 && seabed_depth_m <= 1000,
          "seabed_depth_m", seabed_depth_m, "1 to 1000 m");
  require(std::isfinite(initial_depth_m) && initial_depth_m >= 0 &&
              initial_depth_m <= seabed_depth_m - 0.5,
          "initial_depth_m", initial_depth_m, "0 m to 0.5 m above the seabed_depth_m");
  for (int i = 0; i < 3; ++i) {
    const double c = current_ned[static_cast<std::size_t>(i)];
    require(std::isfinite(c) && std::abs(c) <= 3, "current_ned[" + std::to_string(i) + "]", c,
            "-3 to 3 m/s");
  }
  require(std::isfinite(initial_heading_rad) && std::abs(initial_heading_rad) <= 7,
          "initial_heading_rad", initial_heading_rad, "-7 to 7 rad");
  CurrentConfig gusts;
  gusts.gust_sigma_m_s = gust_sigma_m_s;
  gusts.gust_time_s = gust_time_s;
  gusts.gust_clip_m_s = gust_clip_m_s;
  gusts.validate();
  bool profile_known = false;
  std::string profiles;
  for (const auto& n : sensor_profile_names()) {
    profile_known = profile_known || n == sensor_profile;
    profiles += (profiles.empty() ? "" : ", ") + n;
  }
  if (!profile_known) {
    throw std::invalid_argument("simulator config: sensor_profile = '" + sensor_profile +
                                "' is not allowed (one of: " + profiles + ")");
  }
  if (seabed != "textured" && seabed != "bare") {
    throw std::invalid_argument("simulator config: seabed = '" + seabed +
                                "' is not allowed (one of: textured, bare)");
  }
  for (int i = 0; i < 3; ++i) {
    const double b = usbl_bias_ned[static_cast<std::size_t>(i)];
    require(std::isfinite(b) && std::abs(b) <= 10, "usbl_bias_ned[" + std::to_string(i) + "]", b,
            "-10 to 10 m");
  }
  require(bus_voltage_v >= 10 && bus_voltage_v <= 20, "bus_voltage_v", bus_voltage_v,
          "10 to 20 V, the range of the T200 tables");
  require(source_resistance_ohm >= 0 && source_resistance_ohm <= 1, "source_resistance_ohm",
          source_resistance_ohm, "0 to 1 ohm");
  require(step_s >= 1e-4 && step_s <= 1e-2, "step_s", step_s,
          "1e-4 to 1e-2 s; RK4 needs steps well under the fastest time constant");
}

std::int64_t SimConfig::step_ns() const {
  return std::llround(step_s * 1e9);
}

}  // namespace scorpion::vehicle::sim
