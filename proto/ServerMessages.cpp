#include "proto/ServerMessages.hpp"

#include <cmath>
#include <numbers>

#include "vehicle/core/Euler.hpp"

namespace scorpion::proto {

using nlohmann::json;
using vehicle::control::ControlSnapshot;

namespace {

double heading_deg(double yaw) {
  double h = yaw * 180.0 / std::numbers::pi;
  if (h < 0) h += 360.0;
  return h >= 360.0 ? h - 360.0 : h;
}

json pose_json(const ControlSnapshot& s) {
  const auto e = vehicle::core::euler_zyx_from_quaternion(s.state.attitude_wxyz);
  return {{"x", s.state.position_ned[0]},
          {"y", s.state.position_ned[1]},
          {"z", s.state.position_ned[2]},
          {"roll", e[0]},
          {"pitch", e[1]},
          {"yaw", e[2]}};
}

json velocity_json(const ControlSnapshot& s) {
  const auto& v = s.state.velocity_body;
  const auto& w = s.state.rates_body;
  return {{"u", v[0]}, {"v", v[1]}, {"w", v[2]}, {"p", w[0]}, {"q", w[1]}, {"r", w[2]}};
}

json array6(const std::array<double, 6>& a) {
  return json(a);
}

}  // namespace

json pilot_json(const PilotInfo& p) {
  if (!p.held) return nullptr;
  return {{"name", p.name}, {"via", p.via}, {"since_utc_us", p.since_utc_us}};
}

json state_json(const ControlSnapshot& s, const PilotInfo& pilot) {
  const auto e = vehicle::core::euler_zyx_from_quaternion(s.state.attitude_wxyz);
  return {{"armed", s.armed},
          {"mode", std::string(to_string(s.mode))},
          {"pose", pose_json(s)},
          {"position_valid", s.state.position_valid},
          {"velocity", velocity_json(s)},
          {"depth_m", s.state.depth_m},
          {"heading_deg", heading_deg(e[2])},
          {"input_stale", s.input_stale},
          {"t_mono_ns", s.state.t_mono_ns},
          {"t_utc_us", s.state.t_utc_us},
          {"pilot", pilot_json(pilot)}};
}

json telemetry_json(const ControlSnapshot& s, std::uint64_t seq, const PilotInfo& pilot) {
  json j = state_json(s, pilot);
  j["seq"] = seq;
  j["internal"] = {{"pressure_pa", s.state.internal_pressure_pa},
                   {"temperature_c", s.state.internal_temperature_c}};
  if (s.state.internal_humidity_pct >= 0) {
    j["internal"]["humidity_pct"] = s.state.internal_humidity_pct;
  }
  j["power"] = {{"voltage_v", s.state.bus_voltage_v}, {"current_a", s.state.bus_current_a}};
  j["leak"] = s.state.leak;
  json thrusters = json::array();
  for (int i = 0; i < s.thruster_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double max = s.thrust_max_n[k];
    const double delivered = s.state.thrust_n[k];
    thrusters.push_back({{"thrust_n", delivered},
                         {"command_n", s.thrust_cmd_n[k]},
                         {"output_pct", max > 0 ? 100.0 * s.thrust_cmd_n[k] / max : 0.0},
                         {"pwm_us", s.pwm_us[k]},
                         {"current_a", s.current_a[k]},
                         {"saturated", s.saturated[k]},
                         {"enabled", s.thruster_enabled[k]}});
  }
  j["thrusters"] = std::move(thrusters);
  json capacity_pct = json::array();
  for (std::size_t k = 0; k < 6; ++k) {
    const double nominal = s.axis_capacity_nominal[k];
    capacity_pct.push_back(nominal > 0 ? 100.0 * s.axis_capacity[k] / nominal : 0.0);
  }
  j["wrench"] = {{"demand", array6(s.wrench_demand)},
                 {"achieved", array6(s.wrench_achieved)},
                 {"capacity", array6(s.axis_capacity)},
                 {"capacity_pct", std::move(capacity_pct)},
                 {"incremental_held", array6(s.incremental_held)},
                 {"blending", s.blending}};
  j["input"] = {{"age_s", s.input_age_s}, {"stale", s.input_stale}, {"seq", s.input_seq}};
  j["gain"] = s.gain;
  j["loop"] = {{"period_p50_us", s.loop_p50_us},
               {"period_p99_us", s.loop_p99_us},
               {"period_max_us", s.loop_max_us},
               {"overruns", s.loop_overruns},
               {"windows", s.loop_windows}};
  j["setpoints"] = {
      {"depth_held", s.depth_held},       {"depth_m", s.depth_setpoint_m},
      {"heading_held", s.heading_held},   {"heading_deg", heading_deg(s.heading_setpoint_rad)},
      {"position_held", s.position_held}, {"north_m", s.north_setpoint_m},
      {"east_m", s.east_setpoint_m},      {"weathervane", s.weathervane},
      {"nav_sigma_m", s.nav_sigma_m}};
  return j;
}

json state_message(bool armed, vehicle::control::ControlMode mode, bool input_stale,
                   const PilotInfo& pilot, std::int64_t t_mono_ns, std::int64_t t_utc_us) {
  return {{"type", "state"},
          {"armed", armed},
          {"mode", std::string(to_string(mode))},
          {"input_stale", input_stale},
          {"pilot", pilot_json(pilot)},
          {"t_mono_ns", t_mono_ns},
          {"t_utc_us", t_utc_us}};
}

json alert_json(std::uint64_t id, const vehicle::control::ControlEvent& e) {
  json j = {{"type", "alert"},
            {"id", id},
            {"severity", std::string(to_string(e.severity))},
            {"code", std::string(e.code_str())},
            {"message", std::string(e.message_str())},
            {"t_mono_ns", e.t_mono_ns},
            {"t_utc_us", e.t_utc_us}};
  // Only a condition is in force or over; an event just happened.
  if (e.condition) j["active"] = e.alert_active;
  return j;
}

json ws_error(const FieldError& e, std::int64_t id) {
  json j = {{"type", "error"}, {"code", e.code}, {"message", e.message}, {"field", e.field}};
  if (id != 0) j["id"] = id;
  return j;
}

json rest_error(const FieldError& e) {
  return {{"error", {{"code", e.code}, {"message", e.message}, {"field", e.field}}}};
}

}  // namespace scorpion::proto
