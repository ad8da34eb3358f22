#include "vehicle/scenario/Scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "vehicle/control/ControlMode.hpp"
#include "vehicle/sim/HydroParams.hpp"
#include "vehicle/sim/SensorProfiles.hpp"

namespace scorpion::vehicle::scenario {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw ScenarioError("scenario field '" + field + "': " + why);
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Reads the members of one JSON object, naming each by its path; unknown keys are errors,
// so that a misspelt key is not silently ignored.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) fail(path_.empty() ? "(top level)" : path_, "must be a JSON object");
  }
  [[nodiscard]] std::string at(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  void allow(std::initializer_list<const char*> keys) const {
    for (const auto& item : j_.items()) {
      const std::string& k = item.key();
      if (std::find_if(keys.begin(), keys.end(), [&](const char* a) { return k == a; }) ==
          keys.end()) {
        std::string known;
        for (const char* a : keys) known += (known.empty() ? "" : ", ") + std::string(a);
        fail(at(k), "unknown key (known here: " + known + ")");
      }
    }
  }
  [[nodiscard]] bool has(const std::string& key) const { return j_.contains(key); }
  [[nodiscard]] const json& get(const std::string& key) const { return j_.at(key); }
  double number(const std::string& key, double def, double lo, double hi,
                bool required = false) const {
    if (!has(key)) {
      if (required) fail(at(key), "is required");
      return def;
    }
    const json& v = get(key);
    if (!v.is_number()) fail(at(key), "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) {
      std::ostringstream o;
      o << "is " << d << "; allowed " << lo << " to " << hi;
      fail(at(key), o.str());
    }
    return d;
  }
  std::string string(const std::string& key, const std::string& def, bool required = false) const {
    if (!has(key)) {
      if (required) fail(at(key), "is required");
      return def;
    }
    if (!get(key).is_string()) fail(at(key), "must be a string");
    return get(key).get<std::string>();
  }
  bool boolean(const std::string& key, bool def) const {
    if (!has(key)) return def;
    if (!get(key).is_boolean()) fail(at(key), "must be true or false");
    return get(key).get<bool>();
  }
  std::array<double, 3> vec3(const std::string& key, double lo, double hi, bool required) const {
    std::array<double, 3> out{};
    if (!has(key)) {
      if (required) fail(at(key), "is required");
      return out;
    }
    const json& v = get(key);
    if (!v.is_array() || v.size() != 3) fail(at(key), "must be an array of 3 numbers");
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string f = at(key) + "[" + std::to_string(i) + "]";
      if (!v[i].is_number()) fail(f, "must be a number");
      const double d = v[i].get<double>();
      if (!std::isfinite(d) || d < lo || d > hi) {
        std::ostringstream o;
        o << "is " << d << "; allowed " << lo << " to " << hi;
        fail(f, o.str());
      }
      out[i] = d;
    }
    return out;
  }

 private:
  const json& j_;
  std::string path_;
};

// {"action": "fault", "fault": "leak", "params": {"probe_delay_s": 0}} or clear_fault.
void parse_fault(const ObjectReader& r, bool set, ScenarioEvent& e) {
  namespace sf = sim::faults;
  if (set) {
    r.allow({"t_s", "action", "fault", "params"});
  } else {
    r.allow({"t_s", "action", "fault"});
  }
  e.kind = set ? ScenarioEvent::Kind::kFault : ScenarioEvent::Kind::kClearFault;
  const std::string name = r.string("fault", "", true);
  const auto kind = sf::fault_from_string(name);
  if (!kind)
    fail(r.at("fault"), "'" + name + "' is not a fault; use " + std::string(sf::fault_names()));
  if (sf::fault_info(*kind).scope != sf::FaultScope::kVehicle) {
    fail(r.at("fault"), "'" + name +
                            "' acts on scorpiond's cameras or consoles, which a scenario "
                            "does not run; inject it over REST instead");
  }
  e.fault = *kind;
  e.fault_params = sf::default_params(*kind);
  if (!set || !r.has("params")) return;
  const ObjectReader p(r.get("params"), r.at("params"));
  const auto& info = sf::fault_info(*kind);
  for (const auto& item : r.get("params").items()) {
    bool known = false;
    for (std::size_t i = 0; i < info.params.size(); ++i) {
      const auto& fp = info.params[i];
      if (fp.name.empty() || fp.name != item.key()) continue;
      known = true;
      e.fault_params[i] = p.number(item.key(), fp.default_value, fp.min, fp.max, true);
    }
    if (!known) fail(p.at(item.key()), "'" + name + "' has no such parameter");
  }
  if (const std::string why = sf::check_params(*kind, e.fault_params); !why.empty()) {
    fail(r.at("params"), why);
  }
}

ScenarioEvent parse_event(const json& j, const std::string& path, double duration) {
  const ObjectReader r(j, path);
  ScenarioEvent e;
  e.t_s = r.number("t_s", 0, 0, duration, true);
  const std::string action = r.string("action", "", true);
  using K = ScenarioEvent::Kind;
  auto thruster = [&] {
    e.thruster = static_cast<int>(r.number("thruster", -1, 0, 11, true));
    if (r.get("thruster").get<double>() != e.thruster) fail(r.at("thruster"), "must be an integer");
  };
  if (action == "arm" || action == "disarm") {
    r.allow({"t_s", "action"});
    e.kind = action == "arm" ? K::kArm : K::kDisarm;
  } else if (action == "set_mode") {
    r.allow({"t_s", "action", "mode"});
    e.kind = K::kSetMode;
    e.mode = r.string("mode", "", true);
    if (!control::control_mode_from_string(e.mode)) {
      fail(r.at("mode"),
           "'" + e.mode + "' is not a mode; use manual, stabilize, depth_hold or station_keep");
    }
  } else if (action == "sticks") {
    r.allow({"t_s", "action", "surge", "sway", "heave", "yaw"});
    e.kind = K::kSticks;
    e.sticks = {r.number("surge", 0, -1, 1), r.number("sway", 0, -1, 1),
                r.number("heave", 0, -1, 1), r.number("yaw", 0, -1, 1)};
  } else if (action == "current") {
    r.allow({"t_s", "action", "steady_ned"});
    e.kind = K::kCurrent;
    e.vec = r.vec3("steady_ned", -3, 3, true);
  } else if (action == "gusts") {
    r.allow({"t_s", "action", "sigma_m_s", "time_s", "clip_m_s"});
    e.kind = K::kGusts;
    e.gust_sigma_m_s = r.number("sigma_m_s", 0, 0, 1, true);
    e.gust_time_s = r.number("time_s", 5, 0.1, 3600);
    e.gust_clip_m_s = r.number("clip_m_s", 0.1, 0, 1);
  } else if (action == "thruster_fail" || action == "thruster_repair" ||
             action == "thruster_disable" || action == "thruster_enable") {
    r.allow({"t_s", "action", "thruster"});
    e.kind = action == "thruster_fail"      ? K::kThrusterFail
             : action == "thruster_repair"  ? K::kThrusterRepair
             : action == "thruster_disable" ? K::kThrusterDisable
                                            : K::kThrusterEnable;
    thruster();
  } else if (action == "sensor") {
    r.allow({"t_s", "action", "sensor", "working"});
    e.kind = K::kSensor;
    e.sensor = r.string("sensor", "", true);
    if (e.sensor != "dvl" && e.sensor != "usbl") fail(r.at("sensor"), "must be dvl or usbl");
    if (!r.has("working")) fail(r.at("working"), "is required (true or false)");
    e.working = r.boolean("working", true);
  } else if (action == "usbl_bias") {
    r.allow({"t_s", "action", "ned"});
    e.kind = K::kUsblBias;
    e.vec = r.vec3("ned", -10, 10, true);
  } else if (action == "seabed") {
    r.allow({"t_s", "action", "texture"});
    e.kind = K::kSeabed;
    e.texture = r.string("texture", "", true);
    if (e.texture != "textured" && e.texture != "bare") {
      fail(r.at("texture"), "must be textured or bare");
    }
  } else if (action == "fault" || action == "clear_fault") {
    parse_fault(r, action == "fault", e);
  } else {
    fail(r.at("action"), "'" + action +
                             "' is not an action; use arm, disarm, set_mode, sticks, current, "
                             "gusts, thruster_fail, thruster_repair, thruster_disable, "
                             "thruster_enable, sensor, usbl_bias, seabed, fault or clear_fault");
  }
  return e;
}

}  // namespace

Scenario parse_scenario(const json& j) {
  const ObjectReader r(j, "");
  r.allow({"name", "description", "seed", "duration_s", "control_rate_hz", "hydro_preset",
           "sensor_profile", "initial", "current", "usbl_bias_ned", "seabed", "window", "trace_hz",
           "events"});
  Scenario s;
  s.name = r.string("name", "", true);
  s.description = r.string("description", "");
  if (r.has("seed")) {
    if (!r.get("seed").is_number_unsigned()) fail("seed", "must be an integer >= 0");
    s.seed = r.get("seed").get<std::uint64_t>();
  }
  s.duration_s = r.number("duration_s", 60, 0.1, 36000, true);
  s.control_rate_hz = r.number("control_rate_hz", 200, 50, 400);
  s.hydro_preset = r.string("hydro_preset", s.hydro_preset);
  const auto presets = sim::HydroParams::preset_names();
  if (std::find(presets.begin(), presets.end(), s.hydro_preset) == presets.end()) {
    fail("hydro_preset", "'" + s.hydro_preset + "' is unknown; use one of " + join(presets));
  }
  s.sensor_profile = r.string("sensor_profile", s.sensor_profile);
  const auto profiles = sim::sensor_profile_names();
  if (std::find(profiles.begin(), profiles.end(), s.sensor_profile) == profiles.end()) {
    fail("sensor_profile", "'" + s.sensor_profile + "' is unknown; use one of " + join(profiles));
  }
  if (r.has("seabed")) {
    const ObjectReader b(r.get("seabed"), "seabed");
    b.allow({"depth_m", "texture"});
    s.seabed_depth_m = b.number("depth_m", s.seabed_depth_m, 1, 1000);
    s.seabed = b.string("texture", s.seabed);
    if (s.seabed != "textured" && s.seabed != "bare") {
      fail("seabed.texture", "'" + s.seabed + "' is unknown; use one of textured, bare");
    }
  }
  if (r.has("initial")) {
    const ObjectReader i(r.get("initial"), "initial");
    i.allow({"depth_m", "heading_deg"});
    s.initial_depth_m = i.number("depth_m", s.initial_depth_m, 0, 9.5);
    if (s.initial_depth_m > s.seabed_depth_m - 0.5) {
      fail("initial.depth_m", "must be at least 0.5 m above seabed.depth_m");
    }
    s.initial_heading_deg = i.number("heading_deg", 0, -180, 180);
  }
  if (r.has("current")) {
    const ObjectReader c(r.get("current"), "current");
    c.allow({"steady_ned", "gust_sigma_m_s", "gust_time_s", "gust_clip_m_s"});
    s.current_ned = c.vec3("steady_ned", -3, 3, false);
    s.gust_sigma_m_s = c.number("gust_sigma_m_s", 0, 0, 1);
    s.gust_time_s = c.number("gust_time_s", 5, 0.1, 3600);
    s.gust_clip_m_s = c.number("gust_clip_m_s", 0.1, 0, 1);
  }
  s.usbl_bias_ned = r.vec3("usbl_bias_ned", -10, 10, false);
  s.window_start_s = 0;
  s.window_end_s = s.duration_s;
  if (r.has("window")) {
    const ObjectReader w(r.get("window"), "window");
    w.allow({"start_s", "end_s"});
    s.window_start_s = w.number("start_s", 0, 0, s.duration_s);
    s.window_end_s = w.number("end_s", s.duration_s, 0, s.duration_s);
    if (s.window_end_s <= s.window_start_s) {
      fail("window.end_s", "must be after window.start_s");
    }
  }
  s.trace_hz = r.number("trace_hz", 10, 0.1, s.control_rate_hz);
  if (r.has("events")) {
    const json& ev = r.get("events");
    if (!ev.is_array()) fail("events", "must be an array of event objects");
    for (std::size_t i = 0; i < ev.size(); ++i) {
      s.events.push_back(parse_event(ev[i], "events[" + std::to_string(i) + "]", s.duration_s));
    }
  }
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t_s < b.t_s; });
  return s;
}

sim::SimConfig Scenario::sim_config() const {
  sim::SimConfig c;
  c.hydro_preset = hydro_preset;
  c.seed = seed;
  c.initial_depth_m = initial_depth_m;
  c.initial_heading_rad = initial_heading_deg / (180 / std::numbers::pi);
  c.current_ned = current_ned;
  c.gust_sigma_m_s = gust_sigma_m_s;
  c.gust_time_s = gust_time_s;
  c.gust_clip_m_s = gust_clip_m_s;
  c.sensor_profile = sensor_profile;
  c.usbl_bias_ned = usbl_bias_ned;
  c.seabed_depth_m = seabed_depth_m;
  c.seabed = seabed;
  return c;
}

Scenario load_scenario_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError("scenario file '" + path + "' cannot be read: check the path");
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw ScenarioError("scenario file '" + path + "' is not valid JSON");
  try {
    return parse_scenario(j);
  } catch (const ScenarioError& e) {
    throw ScenarioError(path + ": " + e.what());
  }
}

}  // namespace scorpion::vehicle::scenario
