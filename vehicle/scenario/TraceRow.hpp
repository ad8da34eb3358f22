#pragma once

#include <array>

namespace scorpion::vehicle::scenario {

// One sample of a run, for the CSV trace and the SVG plot (SI units, angles in degrees as
// the column names say).
struct TraceRow {
  double t_s = 0;
  int mode = 0;  // ControlMode as an integer
  std::array<double, 3> truth_ned_m{};
  std::array<double, 3> estimate_ned_m{};
  std::array<double, 3> setpoint_ned_m{};  // north/east held (or NaN-free last), depth
  bool position_held = false;
  double truth_yaw_deg = 0;
  double yaw_setpoint_deg = 0;
  double control_error_m = 0;
  double truth_error_m = 0;
  double nav_sigma_m = 0;
  std::array<double, 2> current_ne_m_s{};
  double bus_power_w = 0;
  std::array<double, 6> wrench_demand{};  // N, N m
  bool saturated = false;
};

}  // namespace scorpion::vehicle::scenario
