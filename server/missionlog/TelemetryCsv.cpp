#include "server/missionlog/TelemetryCsv.hpp"

#include <cmath>
#include <numbers>

#include "server/recording/CsvText.hpp"
#include "vehicle/core/Euler.hpp"

namespace scorpion::server::missionlog {

namespace {

using recording::CsvText;
constexpr double kDeg = 180.0 / std::numbers::pi;

void num(std::string& out, double v, int decimals) {
  out += ',';
  if (std::isfinite(v)) CsvText::number(out, v, decimals);
}

void flag(std::string& out, bool v) {
  out += v ? ",1" : ",0";
}

}  // namespace

std::string TelemetryCsv::header(int thrusters) {
  std::string h =
      "t_utc_us,t_mono_ns,armed,mode,depth_m,roll_deg,pitch_deg,heading_deg,position_valid,"
      "north_m,east_m,down_m,u_mps,v_mps,w_mps,p_dps,q_dps,r_dps,hull_pressure_pa,"
      "hull_temperature_c,hull_humidity_pct,bus_voltage_v,bus_current_a,leak,input_stale,gain,"
      "depth_setpoint_m,heading_setpoint_deg,north_setpoint_m,east_setpoint_m";
  for (int i = 0; i < thrusters; ++i) {
    const std::string t = "t" + std::to_string(i + 1);
    h += "," + t + "_thrust_n," + t + "_pwm_us";
  }
  h += '\n';
  return h;
}

void TelemetryCsv::append_row(std::string& out, const vehicle::control::ControlSnapshot& s,
                              int thrusters) {
  const auto& st = s.state;
  CsvText::integer(out, st.t_utc_us);
  out += ',';
  CsvText::integer(out, st.t_mono_ns);
  flag(out, s.armed);
  out += ',';
  out += vehicle::control::to_string(s.mode);
  num(out, st.depth_m, 3);
  const auto rpy = vehicle::core::euler_zyx_from_quaternion(st.attitude_wxyz);
  num(out, rpy[0] * kDeg, 2);
  num(out, rpy[1] * kDeg, 2);
  double heading = std::fmod(rpy[2] * kDeg, 360.0);
  if (heading < 0) heading += 360.0;
  num(out, heading, 2);
  flag(out, st.position_valid);
  for (int i = 0; i < 3; ++i) {
    if (st.position_valid) {
      num(out, st.position_ned[static_cast<std::size_t>(i)], 3);
    } else {
      out += ',';
    }
  }
  for (const double v : st.velocity_body) num(out, v, 3);
  for (const double r : st.rates_body) num(out, r * kDeg, 2);
  num(out, st.internal_pressure_pa, 0);
  num(out, st.internal_temperature_c, 2);
  if (st.internal_humidity_pct >= 0) {
    num(out, st.internal_humidity_pct, 1);
  } else {
    out += ',';  // no such sensor
  }
  num(out, st.bus_voltage_v, 2);
  num(out, st.bus_current_a, 2);
  flag(out, st.leak);
  flag(out, s.input_stale);
  num(out, s.gain, 2);
  // A setpoint only while it is held: an empty field says the axis is the pilot's.
  const auto held = [&](bool on, double v, int decimals) {
    if (on) {
      num(out, v, decimals);
    } else {
      out += ',';
    }
  };
  held(s.depth_held, s.depth_setpoint_m, 3);
  held(s.heading_held, std::fmod(s.heading_setpoint_rad * kDeg + 360.0, 360.0), 2);
  held(s.position_held, s.north_setpoint_m, 3);
  held(s.position_held, s.east_setpoint_m, 3);
  for (int i = 0; i < thrusters; ++i) {
    if (i < s.thruster_count) {
      const auto k = static_cast<std::size_t>(i);
      num(out, st.thrust_n[k], 2);
      num(out, s.pwm_us[k], 0);
    } else {
      out += ",,";
    }
  }
  out += '\n';
}

}  // namespace scorpion::server::missionlog
