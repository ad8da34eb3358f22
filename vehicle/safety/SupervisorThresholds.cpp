#include "vehicle/safety/SupervisorThresholds.hpp"

#include <cmath>

namespace scorpion::vehicle::safety {

std::string SupervisorThresholds::check() const {
  struct Field {
    const char* name;
    double value;
    double min;
    double max;
  };
  const Field fields[] = {
      {"hull_temperature_warn_c", hull_temperature_warn_c, 0, 150},
      {"hull_temperature_critical_c", hull_temperature_critical_c, 0, 150},
      {"hull_temperature_hysteresis_c", hull_temperature_hysteresis_c, 0, 20},
      {"hull_pressure_rise_warn_pa", hull_pressure_rise_warn_pa, 100, 100000},
      {"hull_pressure_rise_critical_pa", hull_pressure_rise_critical_pa, 100, 100000},
      {"hull_pressure_hysteresis_pa", hull_pressure_hysteresis_pa, 0, 20000},
      {"hull_humidity_warn_pct", hull_humidity_warn_pct, 1, 100},
      {"hull_humidity_hysteresis_pct", hull_humidity_hysteresis_pct, 0, 50},
      {"voltage_warn_v", voltage_warn_v, 0, 60},
      {"voltage_critical_v", voltage_critical_v, 0, 60},
      {"voltage_hysteresis_v", voltage_hysteresis_v, 0, 5},
      {"voltage_hold_s", voltage_hold_s, 0, 60},
      {"current_warn_a", current_warn_a, 1, 1000},
      {"current_critical_a", current_critical_a, 1, 1000},
      {"current_unexplained_a", current_unexplained_a, 1, 1000},
      {"current_hold_s", current_hold_s, 0, 60},
      {"depth_frozen_s", depth_frozen_s, 0.1, 60},
      {"depth_noise_warn_m", depth_noise_warn_m, 0.001, 10},
      {"heading_drift_warn_deg", heading_drift_warn_deg, 0.1, 180},
      {"heading_window_s", heading_window_s, 1, 600},
      {"dvl_lost_s", dvl_lost_s, 0.1, 60},
      {"usbl_lost_s", usbl_lost_s, 0.1, 60},
      {"thruster_min_command_n", thruster_min_command_n, 0.1, 100},
      {"thruster_dead_fraction", thruster_dead_fraction, 0, 1},
      {"thruster_weak_fraction", thruster_weak_fraction, 0, 1},
      {"thruster_hold_s", thruster_hold_s, 0.05, 60},
      {"repeat_s", repeat_s, 0.5, 600},
  };
  for (const auto& f : fields) {
    if (!std::isfinite(f.value) || f.value < f.min || f.value > f.max) {
      return std::string("alerts.") + f.name + " = " + std::to_string(f.value) +
             " is out of range (" + std::to_string(f.min) + " to " + std::to_string(f.max) + ")";
    }
  }
  if (hull_temperature_critical_c <= hull_temperature_warn_c) {
    return "alerts.hull_temperature_critical_c must be above alerts.hull_temperature_warn_c";
  }
  if (hull_pressure_rise_critical_pa <= hull_pressure_rise_warn_pa) {
    return "alerts.hull_pressure_rise_critical_pa must be above alerts.hull_pressure_rise_warn_pa";
  }
  if (voltage_critical_v >= voltage_warn_v) {
    return "alerts.voltage_critical_v must be below alerts.voltage_warn_v";
  }
  if (current_critical_a <= current_warn_a) {
    return "alerts.current_critical_a must be above alerts.current_warn_a";
  }
  if (thruster_dead_fraction >= thruster_weak_fraction) {
    return "alerts.thruster_dead_fraction must be below alerts.thruster_weak_fraction";
  }
  return {};
}

}  // namespace scorpion::vehicle::safety
