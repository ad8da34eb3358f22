#pragma once

#include <string>

namespace scorpion::vehicle::safety {

// When the supervisor raises, escalates and clears its alerts (config section `alerts`).
// Each level has a hysteresis band so that a reading on the line does not chatter.
struct SupervisorThresholds {
  double hull_temperature_warn_c = 45;
  double hull_temperature_critical_c = 55;
  double hull_temperature_hysteresis_c = 2;
  // Pressure in the sealed tube above what it was at start-up (water pushing in, or heat).
  double hull_pressure_rise_warn_pa = 3000;
  double hull_pressure_rise_critical_pa = 10000;
  double hull_pressure_hysteresis_pa = 500;
  double hull_humidity_warn_pct = 70;
  double hull_humidity_hysteresis_pct = 5;
  // The bus (12 V converters): low voltage held for voltage_hold_s, so that a hard manoeuvre's
  // momentary sag does not alarm.
  double voltage_warn_v = 10.8;
  double voltage_critical_v = 10.3;
  double voltage_hysteresis_v = 0.3;
  double voltage_hold_s = 2;
  double current_warn_a = 125;
  double current_critical_a = 150;
  // Bus current beyond what the thrusters' own tables explain (a short, water on a connector).
  double current_unexplained_a = 15;
  double current_hold_s = 1;
  // Depth sensor: a reading that does not change at all for this long is stuck (a live
  // sensor's noise always moves it); noise estimated from second differences of the readings.
  double depth_frozen_s = 2;
  double depth_noise_warn_m = 0.05;
  // AHRS heading against the integrated gyro, over a window of heading_window_s.
  double heading_drift_warn_deg = 3;
  double heading_window_s = 10;
  double dvl_lost_s = 1;
  double usbl_lost_s = 3;
  // A thruster asked for at least thruster_min_command_n that delivers less than the dead
  // fraction of it for thruster_hold_s is dead; less than the weak fraction, weak.
  double thruster_min_command_n = 5;
  double thruster_dead_fraction = 0.2;
  double thruster_weak_fraction = 0.7;
  double thruster_hold_s = 0.75;
  // How often an unacknowledged critical alert (the leak first of all) is announced again.
  double repeat_s = 5;

  // Empty when usable; otherwise names the first bad field and what is allowed.
  [[nodiscard]] std::string check() const;
};

}  // namespace scorpion::vehicle::safety
