#include "server/alerts/AlertsConfig.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace scorpion::server::alerts {

using nlohmann::json;
using vehicle::safety::SupervisorThresholds;

namespace {

struct NumberKey {
  const char* name;
  double SupervisorThresholds::*field;
  const char* description;
};

constexpr std::array<NumberKey, 27> kNumbers{{
    {"hull_temperature_warn_c", &SupervisorThresholds::hull_temperature_warn_c,
     "electronics temperature that raises a warning, C"},
    {"hull_temperature_critical_c", &SupervisorThresholds::hull_temperature_critical_c,
     "electronics temperature that makes it critical, C"},
    {"hull_temperature_hysteresis_c", &SupervisorThresholds::hull_temperature_hysteresis_c,
     "how far it must fall back before the level drops, C"},
    {"hull_pressure_rise_warn_pa", &SupervisorThresholds::hull_pressure_rise_warn_pa,
     "hull pressure above its value at start-up that raises a warning, Pa"},
    {"hull_pressure_rise_critical_pa", &SupervisorThresholds::hull_pressure_rise_critical_pa,
     "hull pressure rise that makes it critical, Pa"},
    {"hull_pressure_hysteresis_pa", &SupervisorThresholds::hull_pressure_hysteresis_pa,
     "hysteresis of the pressure levels, Pa"},
    {"hull_humidity_warn_pct", &SupervisorThresholds::hull_humidity_warn_pct,
     "hull humidity that raises a warning, %"},
    {"hull_humidity_hysteresis_pct", &SupervisorThresholds::hull_humidity_hysteresis_pct,
     "hysteresis of the humidity warning, %"},
    {"voltage_warn_v", &SupervisorThresholds::voltage_warn_v,
     "bus voltage below which a warning is raised, V"},
    {"voltage_critical_v", &SupervisorThresholds::voltage_critical_v,
     "bus voltage below which it is critical, V"},
    {"voltage_hysteresis_v", &SupervisorThresholds::voltage_hysteresis_v,
     "hysteresis of the voltage levels, V"},
    {"voltage_hold_s", &SupervisorThresholds::voltage_hold_s,
     "how long the voltage must stay low before the alert (a hard manoeuvre sags briefly), s"},
    {"current_warn_a", &SupervisorThresholds::current_warn_a,
     "bus current above which a warning is raised, A"},
    {"current_critical_a", &SupervisorThresholds::current_critical_a,
     "bus current above which it is critical, A"},
    {"current_unexplained_a", &SupervisorThresholds::current_unexplained_a,
     "bus current beyond what the thrusters draw that raises a warning (a short), A"},
    {"current_hold_s", &SupervisorThresholds::current_hold_s,
     "how long the current must stay high before the alert, s"},
    {"depth_frozen_s", &SupervisorThresholds::depth_frozen_s,
     "a depth reading unchanged this long is stuck, s"},
    {"depth_noise_warn_m", &SupervisorThresholds::depth_noise_warn_m,
     "depth noise (from second differences) that raises a warning, m"},
    {"heading_drift_warn_deg", &SupervisorThresholds::heading_drift_warn_deg,
     "AHRS heading against the integrated gyro that raises a warning, deg"},
    {"heading_window_s", &SupervisorThresholds::heading_window_s,
     "the window over which heading and gyro are compared, s"},
    {"dvl_lost_s", &SupervisorThresholds::dvl_lost_s, "DVL silence that raises a warning, s"},
    {"usbl_lost_s", &SupervisorThresholds::usbl_lost_s, "USBL silence that raises a warning, s"},
    {"thruster_min_command_n", &SupervisorThresholds::thruster_min_command_n,
     "the least command a thruster is judged on, N"},
    {"thruster_dead_fraction", &SupervisorThresholds::thruster_dead_fraction,
     "delivered below this fraction of the command: the thruster is dead"},
    {"thruster_weak_fraction", &SupervisorThresholds::thruster_weak_fraction,
     "delivered below this fraction of the command: the thruster is weak"},
    {"thruster_hold_s", &SupervisorThresholds::thruster_hold_s,
     "how long a thruster must fall short before the alert, s"},
    {"repeat_s", &SupervisorThresholds::repeat_s,
     "an unacknowledged critical alert (a leak) is announced again this often, s"},
}};

[[noreturn]] void fail(const std::string& origin, const std::string& key, const json& v,
                       const std::string& why) {
  throw std::runtime_error(origin + ": key '" + key + "' has value " + v.dump() + ": " + why);
}

}  // namespace

void apply_alerts_section(const json& body, vehicle::control::ControlLoopConfig& cfg,
                          const std::string& origin) {
  if (!body.is_object()) fail(origin, "alerts", body, "a section must be an object of keys");
  SupervisorThresholds t = cfg.alerts;
  for (const auto& [name, v] : body.items()) {
    const std::string key = "alerts." + name;
    if (name == "surface_on_leak" || name == "hold_on_dvl_loss") {
      if (!v.is_boolean()) fail(origin, key, v, "must be true or false");
      (name == "surface_on_leak" ? cfg.surface_on_leak : cfg.hold_on_dvl_loss) = v.get<bool>();
      continue;
    }
    const NumberKey* k = nullptr;
    for (const auto& n : kNumbers) {
      if (name == n.name) k = &n;
    }
    if (k == nullptr) fail(origin, key, v, "unknown key (see scorpiond --help-config)");
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(origin, key, v, "must be a number");
    t.*(k->field) = v.get<double>();
  }
  if (const std::string why = t.check(); !why.empty()) {
    throw std::runtime_error(origin + ": " + why);
  }
  cfg.alerts = t;
}

json alerts_section_json(const vehicle::control::ControlLoopConfig& cfg) {
  json j = json::object();
  for (const auto& n : kNumbers) j[n.name] = cfg.alerts.*(n.field);
  j["surface_on_leak"] = cfg.surface_on_leak;
  j["hold_on_dvl_loss"] = cfg.hold_on_dvl_loss;
  return j;
}

std::string alerts_keys_reference() {
  const SupervisorThresholds d;
  std::string out;
  for (const auto& n : kNumbers) {
    out += std::string("  alerts.") + n.name + " (number, default " + json(d.*(n.field)).dump() +
           ")\n      " + n.description + "\n";
  }
  out +=
      "  alerts.surface_on_leak (boolean, default false)\n"
      "      on a leak while armed: depth hold with the setpoint at the surface\n"
      "  alerts.hold_on_dvl_loss (boolean, default false)\n"
      "      on a DVL loss in manual or stabilize: depth hold\n";
  return out;
}

}  // namespace scorpion::server::alerts
