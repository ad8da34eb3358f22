#include "server/ServerConfig.hpp"

#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "server/ThrusterLayoutJson.hpp"
#include "server/alerts/AlertsConfig.hpp"
#include "server/video/CameraJson.hpp"
#include "vehicle/sim/HydroParams.hpp"
#include "vehicle/sim/SensorProfiles.hpp"

namespace scorpion::server {

namespace {

using nlohmann::json;

struct Key {
  const char* section;
  const char* name;
  std::string type;  // number, integer, string, enum:a,b,c, vec3
  double min;
  double max;
  const char* description;
  // Applies a value that has passed the type/range check; returns an error text or "".
  std::function<std::string(const json&, ServerConfig&)> set;
  std::function<json(const ServerConfig&)> get;
  // A live key is a parameter: it can be changed while scorpiond runs (PUT /parameters).
  bool live = false;
  const char* unit = "";
};

// Marks a key as a live parameter with its unit.
Key live(const char* unit, Key k) {
  k.live = true;
  k.unit = unit;
  return k;
}

// A key that is one field of ServerConfig: ref is a generic lambda naming the field, so the
// same expression serves the setter (non-const) and the getter (const).
template <typename Ref>
Key bound(const char* section, const char* name, std::string type, double min, double max,
          const char* description, Ref ref) {
  using T = std::decay_t<decltype(ref(std::declval<ServerConfig&>()))>;
  return {section,
          name,
          std::move(type),
          min,
          max,
          description,
          [ref](const json& v, ServerConfig& c) {
            ref(c) = v.get<T>();
            return std::string();
          },
          [ref](const ServerConfig& c) { return json(ref(c)); }};
}

std::string_view name_of(const std::string& name) {
  return name;
}
template <typename E>
std::string_view name_of(const std::pair<E, std::string_view>& entry) {
  return entry.second;
}

// "enum:a,b,c" from a table of names: the check, the error and --help-config all read the one
// table the module parses with, so none of them can miss a value.
template <typename Names>
std::string enum_type(const Names& names) {
  std::string t = "enum:";
  for (const auto& n : names) {
    if (t.size() > 5) t += ",";
    t += name_of(n);
  }
  return t;
}

// A key whose value is an enum of the module's own, through its table of names (static
// storage: the lambdas keep a reference).
template <typename E, std::size_t N, typename Ref>
Key enum_key(const char* section, const char* name,
             const std::array<std::pair<E, std::string_view>, N>& names, const char* description,
             Ref ref) {
  return {section,
          name,
          enum_type(names),
          0,
          0,
          description,
          [ref, &names](const json& v, ServerConfig& c) {
            for (const auto& [value, n] : names) {
              if (n == v.get<std::string>()) {
                ref(c) = value;
                return std::string();
              }
            }
            return "allowed: " + enum_type(names).substr(5);
          },
          [ref, &names](const ServerConfig& c) {
            for (const auto& [value, n] : names) {
              if (value == ref(c)) return json(std::string(n));
            }
            return json();
          }};
}

const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      bound(
          "server", "listen", "string", 0, 0,
          "address to listen on (127.0.0.1 local only; 0.0.0.0 all interfaces)",
          [](auto& c) -> auto& { return c.listen; }),
      bound(
          "server", "port", "integer", 0, 65535, "HTTP port; 0 picks a free port and prints it",
          [](auto& c) -> auto& { return c.port; }),
      bound(
          "server", "web_root", "string", 0, 0,
          "folder of the browser console; empty = the built-in one",
          [](auto& c) -> auto& { return c.web_root; }),
      bound(
          "server", "ws_idle_timeout_s", "number", 0.5, 60,
          "a WebSocket client that answers no ping for this long is disconnected",
          [](auto& c) -> auto& { return c.ws_idle_timeout_s; }),
      bound(
          "server", "ws_rate_limit", "number", 1, 10000,
          "messages a second one WebSocket client may send (a token bucket; input at 50 Hz "
          "needs 50); more are refused with rate_limited and the socket stays open",
          [](auto& c) -> auto& { return c.ws_rate_limit; }),
      bound(
          "server", "ws_rate_burst", "number", 1, 100000,
          "messages a WebSocket client may send at once above ws_rate_limit (the bucket's size)",
          [](auto& c) -> auto& { return c.ws_rate_burst; }),
      bound(
          "server", "max_clients", "integer", 1, 10000,
          "WebSocket clients at once (pilot and observers); one more is refused with HTTP 503",
          [](auto& c) -> auto& { return c.max_clients; }),
      enum_key(
          "server", "backend", vehicle::backend::kBackendNames,
          "vehicle backend: sim (the built-in simulator), ardusub (a Pixhawk running ArduSub "
          "over MAVLink: see mavlink.url)",
          [](auto& c) -> auto& { return c.backend; }),
      bound(
          "mavlink", "url", "string", 0, 0,
          "the autopilot's link: serial:/dev/ttyACM0:115200, udp-listen:0.0.0.0:14550, "
          "udp:HOST:PORT or tcp:HOST:PORT",
          [](auto& c) -> auto& { return c.mavlink_url; }),
      bound(
          "mavlink", "sysid", "integer", 1, 255,
          "our system id: ArduSub takes MANUAL_CONTROL only from SYSID_MYGCS (255)",
          [](auto& c) -> auto& { return c.mavlink_sysid; }),
      bound(
          "mavlink", "compid", "integer", 1, 255, "our component id (190: a ground station)",
          [](auto& c) -> auto& { return c.mavlink_compid; }),
      bound(
          "mavlink", "manual_control_hz", "number", 25, 50,
          "MANUAL_CONTROL messages per second while a pilot is connected",
          [](auto& c) -> auto& { return c.mavlink_manual_control_hz; }),
      bound(
          "mavlink", "link_timeout_s", "number", 1, 10,
          "no ArduSub heartbeat for this long: the link is down and the vehicle cannot be armed",
          [](auto& c) -> auto& { return c.mavlink_link_timeout_s; }),
      bound(
          "mavlink", "water_density_kg_m3", "number", 990, 1050,
          "water density for depth from pressure: 997 fresh, 1029 sea",
          [](auto& c) -> auto& { return c.water_density_kg_m3; }),
      bound(
          "telemetry", "rate_hz", "number", 1, 50,
          "telemetry pushed to each WebSocket client, per second",
          [](auto& c) -> auto& { return c.telemetry_hz; }),
      bound(
          "control", "rate_hz", "number", 50, 400, "control loop rate",
          [](auto& c) -> auto& { return c.control.rate_hz; }),
      bound(
          "control", "realtime_priority", "integer", 0, 99,
          "SCHED_FIFO priority of the control loop's thread (0 = the normal scheduler); "
          "without the right (root or CAP_SYS_NICE) it runs normally and says so",
          [](auto& c) -> auto& { return c.control.realtime_priority; }),
      live("s", bound(
                    "control", "input_timeout_s", "number", 0.1, 3.0,
                    "pilot input older than this makes the vehicle neutral and raises an alert",
                    [](auto& c) -> auto& { return c.control.input_timeout_s; })),
      live("s", bound(
                    "control", "failsafe_disarm_s", "number", 0, 60,
                    "further stale-input time after which the vehicle disarms (0 = never)",
                    [](auto& c) -> auto& { return c.control.failsafe_disarm_s; })),
      enum_key(
          "control", "initial_mode", vehicle::control::kControlModeNames, "mode at start-up",
          [](auto& c) -> auto& { return c.control.initial_mode; }),
      bound(
          "control", "initial_gain", "number", 0.25, 1.0,
          "stick gain at start-up (steps of 0.25 with the D-pad)",
          [](auto& c) -> auto& { return c.control.initial_gain; }),
      live("fraction", bound(
                           "control", "dead_zone", "number", 0, 0.5,
                           "stick dead zone (fraction of full deflection)",
                           [](auto& c) -> auto& { return c.control.mapping.dead_zone; })),
      live("-", bound(
                    "control", "expo", "number", 0, 1, "stick expo: 0 linear, 1 cubic",
                    [](auto& c) -> auto& { return c.control.mapping.expo; })),
      live("s", bound(
                    "control", "incremental_full_scale_s", "number", 0.5, 20,
                    "incremental thrust: full stick takes the held thrust from 0 to the axis "
                    "capacity in this time (at 100 % gain)",
                    [](auto& c) -> auto& { return c.control.gains.incremental_full_scale_s; })),
      live("s", bound(
                    "control", "mode_blend_s", "number", 0, 5,
                    "a mode switch blends the old wrench into the new mode's over this time (0 = "
                    "no blend)",
                    [](auto& c) -> auto& { return c.control.gains.mode_blend_s; })),
      live("rad/s", bound(
                        "control", "max_yaw_rate", "number", 0.1, 3,
                        "yaw rate at full stick (stabilize, depth hold)",
                        [](auto& c) -> auto& { return c.control.gains.max_yaw_rate; })),
      live("m/s", bound(
                      "control", "max_depth_rate", "number", 0.05, 2,
                      "depth hold: how fast full heave stick moves the depth setpoint",
                      [](auto& c) -> auto& { return c.control.gains.max_depth_rate; })),
      live("m/s", bound(
                      "control", "depth_capture_speed", "number", 0.01, 0.5,
                      "depth hold: the depth is captured once the vertical speed is below this",
                      [](auto& c) -> auto& { return c.control.gains.depth_capture_speed; })),
      live("1/s", bound(
                      "control", "heading_kp", "number", 0, 10,
                      "heading hold: yaw rate asked per radian of heading error",
                      [](auto& c) -> auto& { return c.control.gains.heading_kp; })),
      live("N/m", bound(
                      "pid", "depth_kp", "number", 0, 1000, "depth PID: proportional gain",
                      [](auto& c) -> auto& { return c.control.gains.depth.kp; })),
      live("N/(m s)", bound(
                          "pid", "depth_ki", "number", 0, 500, "depth PID: integral gain",
                          [](auto& c) -> auto& { return c.control.gains.depth.ki; })),
      live("N s/m", bound(
                        "pid", "depth_kd", "number", 0, 500,
                        "depth PID: derivative gain (on the measured vertical speed)",
                        [](auto& c) -> auto& { return c.control.gains.depth.kd; })),
      live("N m/rad", bound(
                          "pid", "roll_kp", "number", 0, 200, "roll levelling PID: proportional",
                          [](auto& c) -> auto& { return c.control.gains.roll.kp; })),
      live("N m/(rad s)", bound(
                              "pid", "roll_ki", "number", 0, 100, "roll levelling PID: integral",
                              [](auto& c) -> auto& { return c.control.gains.roll.ki; })),
      live("N m s/rad",
           bound(
               "pid", "roll_kd", "number", 0, 100, "roll levelling PID: derivative (on the gyro)",
               [](auto& c) -> auto& { return c.control.gains.roll.kd; })),
      live("N m/rad", bound(
                          "pid", "pitch_kp", "number", 0, 200, "pitch levelling PID: proportional",
                          [](auto& c) -> auto& { return c.control.gains.pitch.kp; })),
      live("N m/(rad s)", bound(
                              "pid", "pitch_ki", "number", 0, 100, "pitch levelling PID: integral",
                              [](auto& c) -> auto& { return c.control.gains.pitch.ki; })),
      live("N m s/rad",
           bound(
               "pid", "pitch_kd", "number", 0, 100, "pitch levelling PID: derivative (on the gyro)",
               [](auto& c) -> auto& { return c.control.gains.pitch.kd; })),
      live("N m s/rad", bound(
                            "pid", "yaw_rate_kp", "number", 0, 100, "yaw-rate PID: proportional",
                            [](auto& c) -> auto& { return c.control.gains.yaw_rate.kp; })),
      live("N m/rad", bound(
                          "pid", "yaw_rate_ki", "number", 0, 100, "yaw-rate PID: integral",
                          [](auto& c) -> auto& { return c.control.gains.yaw_rate.ki; })),
      bound(
          "allocation", "bus_voltage_v", "number", 10, 20,
          "thruster supply voltage: the T200 limits and currents are interpolated from the "
          "measured tables at 10-20 V (the simulator supplies the same bus)",
          [](auto& c) -> auto& { return c.allocation.bus_voltage_v; }),
      live("A", bound(
                    "allocation", "current_budget_a", "number", 1, 500,
                    "total current all thrusters may draw together (the converters' limit)",
                    [](auto& c) -> auto& { return c.allocation.current_budget_a; })),
      live("N/s", bound(
                      "allocation", "slew_n_per_s", "number", 10, 10000,
                      "how fast a thruster's command may change",
                      [](auto& c) -> auto& { return c.allocation.slew_n_per_s; })),
      bound(
          "webrtc", "ice_addresses", "string", 0, 0,
          "addresses WebRTC offers, comma-separated; empty = every up, non-loopback interface",
          [](auto& c) -> auto& { return c.webrtc_ice_addresses; }),
      bound(
          "webrtc", "ice_loopback", "enum:auto,always", 0, 0,
          "offer 127.0.0.1 too: auto = only when no other address exists",
          [](auto& c) -> auto& { return c.webrtc_ice_loopback; }),
      bound(
          "webrtc", "test_camera", "string", 0, 0,
          "id of an extra live test-pattern camera for WebRTC and recording (640x360 at 15 fps, "
          "capture time drawn into each frame; for benches and tests); empty = none",
          [](auto& c) -> auto& { return c.webrtc_test_camera; }),
      bound(
          "recording", "dir", "string", 0, 0,
          "folder the vehicle records video into (created when missing)",
          [](auto& c) -> auto& { return c.recording_dir; }),
      bound(
          "calibration", "dir", "string", 0, 0,
          "folder of the cameras' calibration files, <camera id>.yml (scorpion calibrate); "
          "GET /api/v1/cameras publishes a camera's file once it exists; empty = none",
          [](auto& c) -> auto& { return c.calibration_dir; }),
      bound(
          "mission_log", "dir", "string", 0, 0,
          "folder of the mission logs, one folder per dive: telemetry.csv, events.csv "
          "(docs/missionlog.md; created when missing)",
          [](auto& c) -> auto& { return c.mission_log_dir; }),
      bound(
          "mission_log", "start", "enum:arm,always,off", 0, 0,
          "when a dive's log opens: arm = on arming; always = at start-up too (the deck checks "
          "are logged); off = no mission log",
          [](auto& c) -> auto& { return c.mission_log_start; }),
      bound(
          "mission_log", "telemetry_hz", "number", 0.1, 100,
          "telemetry rows a second in telemetry.csv",
          [](auto& c) -> auto& { return c.mission_log_telemetry_hz; }),
      bound(
          "mission_log", "end_after_disarm_s", "number", 0, 3600,
          "a dive's log closes this long after a disarm (arming again before goes on in it)",
          [](auto& c) -> auto& { return c.mission_log_end_after_disarm_s; }),
      bound(
          "mission_log", "rotate_mb", "number", 0.01, 4096,
          "a log file past this size goes on in the next one (telemetry.1.csv, ...)",
          [](auto& c) -> auto& { return c.mission_log_rotate_mb; }),
      bound(
          "photosphere", "dir", "string", 0, 0,
          "folder the photospheres are kept in, one folder each: the sweep's frames, pano.jpg "
          "and photosphere.json (created when missing)",
          [](auto& c) -> auto& { return c.photosphere_dir; }),
      bound(
          "photosphere", "max_width", "integer", 256, 16384,
          "a photosphere's width at most in pixels (its height is half)",
          [](auto& c) -> auto& { return c.photosphere_max_width; }),
      bound(
          "sim", "seed", "integer", 0, 9.007199254740991e15, "simulator random seed (sensor noise)",
          [](auto& c) -> auto& { return c.sim.seed; }),
      bound(
          "sim", "initial_depth_m", "number", 0, 10, "depth at which the simulated vehicle starts",
          [](auto& c) -> auto& { return c.sim.initial_depth_m; }),
      bound(
          "sim", "seabed_depth_m", "number", 1, 100,
          "depth of the flat simulated seabed (physics contact and the synthetic cameras' scene)",
          [](auto& c) -> auto& { return c.sim.seabed_depth_m; }),
      bound(
          "sim", "current_ned", "vec3", -2, 2, "steady water current, m/s north, east, down",
          [](auto& c) -> auto& { return c.sim.current_ned; }),
      bound(
          "sim", "hydro_preset", enum_type(vehicle::sim::HydroParams::preset_names()), 0, 0,
          "hull hydrodynamics: von_benzon_2022 (BlueROV2 Heavy identified, scaled to 17.6 kg and "
          "the vehicle's size) or wu_2018 (the low-damping set, for robustness checks)",
          [](auto& c) -> auto& { return c.sim.hydro_preset; }),
      bound(
          "sim", "sensor_profile", enum_type(vehicle::sim::sensor_profile_names()), 0, 0,
          "simulated position sensors: dvl (dead reckoning), usbl (USBL + DVL), visual (the down "
          "camera's visual odometry; scripted scenarios attach the camera, scorpiond does not yet, "
          "so it reports no position), none (no position: station keeping is refused)",
          [](auto& c) -> auto& { return c.sim.sensor_profile; }),
      bound(
          "sim", "usbl_bias_ned", "vec3", -10, 10,
          "fixed error of the simulated USBL fixes, m north, east, down",
          [](auto& c) -> auto& { return c.sim.usbl_bias_ned; }),
      bound(
          "sim", "gust_sigma_m_s", "number", 0, 1,
          "gusts on the simulated current: Gauss-Markov sigma (5 s, clipped at 2 sigma)",
          [](auto& c) -> auto& { return c.sim.gust_sigma_m_s; }),
      live("1/s", bound(
                      "station_keeping", "position_kp", "number", 0.1, 10,
                      "m/s of velocity demand per m of position error",
                      [](auto& c) -> auto& { return c.control.gains.station.position_kp; })),
      live("N s/m",
           bound(
               "station_keeping", "velocity_kp", "number", 0, 2000, "N per m/s of velocity error",
               [](auto& c) -> auto& { return c.control.gains.station.velocity.kp; })),
      live("N/m", bound(
                      "station_keeping", "velocity_ki", "number", 0, 2000,
                      "N per m of integrated velocity error",
                      [](auto& c) -> auto& { return c.control.gains.station.velocity.ki; })),
      live("m/s", bound(
                      "station_keeping", "max_speed_m_s", "number", 0.05, 2,
                      "limit of the horizontal velocity demand",
                      [](auto& c) -> auto& { return c.control.gains.station.max_speed_m_s; })),
      live("m/s^2", bound(
                        "station_keeping", "max_accel_m_s2", "number", 0.01, 5,
                        "rate limit of the velocity demand",
                        [](auto& c) -> auto& { return c.control.gains.station.max_accel_m_s2; })),
      live("m/s", bound(
                      "station_keeping", "pilot_speed_m_s", "number", 0, 2,
                      "body velocity at full surge/sway stick (times the stick gain)",
                      [](auto& c) -> auto& { return c.control.gains.station.pilot_speed_m_s; })),
      live("deg/s",
           bound(
               "station_keeping", "weathervane_deg_s", "number", 0, 30,
               "weathervane: how fast station keeping turns the bow (the strong side) "
               "into the current when the thrusters need it; 0 = off",
               [](auto& c) -> auto& { return c.control.gains.weathervane.turn_rate_deg_s; })),
      live("fraction",
           bound(
               "station_keeping", "weathervane_engage", "number", 0.1, 1,
               "weathervane: turn once the steady force exceeds this share of what the "
               "thrusters hold in that direction",
               [](auto& c) -> auto& { return c.control.gains.weathervane.engage_fraction; })),
  };
  return k;
}

std::string check(const Key& k, const json& v) {
  const std::string type = k.type;
  if (type == "number") {
    if (!v.is_number()) return "must be a number";
    const double d = v.get<double>();
    if (!(d >= k.min && d <= k.max)) {
      std::ostringstream o;
      o << "allowed " << k.min << " to " << k.max;
      return o.str();
    }
  } else if (type == "integer") {
    if (!v.is_number_integer()) return "must be an integer";
    const double d = v.get<double>();
    if (!(d >= k.min && d <= k.max)) {
      std::ostringstream o;
      o << "allowed " << static_cast<long long>(k.min) << " to " << static_cast<long long>(k.max);
      return o.str();
    }
  } else if (type == "string") {
    if (!v.is_string()) return "must be a string";
  } else if (type.rfind("enum:", 0) == 0) {
    if (!v.is_string()) return "must be a string, one of " + type.substr(5);
    const std::string s = v.get<std::string>();
    std::stringstream opts(type.substr(5));
    std::string o;
    bool found = false;
    while (std::getline(opts, o, ',')) found = found || o == s;
    if (!found) return "allowed: " + type.substr(5);
  } else if (type == "vec3") {
    if (!v.is_array() || v.size() != 3) return "must be an array of 3 numbers";
    for (const auto& e : v) {
      if (!e.is_number() || e.get<double>() < k.min || e.get<double>() > k.max) {
        std::ostringstream o;
        o << "each entry must be a number from " << k.min << " to " << k.max;
        return o.str();
      }
    }
  }
  return {};
}

}  // namespace

void apply_config_json(const json& j, ServerConfig& cfg, const std::string& origin) {
  auto fail = [&](const std::string& key, const json& v, const std::string& why) {
    throw std::runtime_error(origin + ": key '" + key + "' has value " + v.dump() + ": " + why);
  };
  if (!j.is_object()) {
    throw std::runtime_error(origin + ": the configuration must be a JSON object of sections");
  }
  for (const auto& [section, body] : j.items()) {
    if (section == "cameras") {  // an object of cameras by id, not of keys
      cfg.cameras = video::cameras_from_json(body, origin);
      continue;
    }
    if (section == "perception") {  // an object of cameras by id
      cfg.perception = perception::perception_from_json(body, origin);
      if (body.contains("known_sizes_m")) {
        cfg.known_sizes_m = perception::known_sizes_from_json(body["known_sizes_m"], origin);
      }
      continue;
    }
    if (section == "auth" || section == "pilot") {  // server/auth/AuthConfig
      (section == "auth" ? auth::apply_auth_section : auth::apply_pilot_section)(body, cfg.auth,
                                                                                 origin);
      continue;
    }
    if (section == "janus") {  // server/janus/JanusConfig: the topside media server
      janus::apply_janus_section(body, cfg.janus, origin);
      continue;
    }
    if (section == "alerts") {  // server/alerts/AlertsConfig: the supervisor's thresholds
      alerts::apply_alerts_section(body, cfg.control, origin);
      continue;
    }
    if (section == "thrusters") {  // an array of thrusters in output order
      cfg.thrusters = thruster_layout_from_json(body, origin);
      continue;
    }
    if (!body.is_object()) fail(section, body, "a section must be an object of keys");
    for (const auto& [name, value] : body.items()) {
      const Key* key = nullptr;
      for (const auto& k : keys()) {
        if (section == k.section && name == k.name) key = &k;
      }
      const std::string dotted = section + "." + name;
      if (key == nullptr) fail(dotted, value, "unknown key (see scorpiond --help-config)");
      if (auto why = check(*key, value); !why.empty()) fail(dotted, value, why);
      if (auto why = key->set(value, cfg); !why.empty()) fail(dotted, value, why);
    }
  }
}

void load_config_file(const std::string& path, ServerConfig& cfg) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("config file '" + path + "' cannot be read: check the path");
  json j = json::parse(in, nullptr, false, true);
  if (j.is_discarded()) {
    throw std::runtime_error("config file '" + path + "' is not valid JSON (comments are allowed)");
  }
  apply_config_json(j, cfg, "config file '" + path + "'");
}

std::string config_reference() {
  std::ostringstream o;
  const ServerConfig defaults;
  o << "Configuration keys (JSON file: {\"section\": {\"key\": value}}):\n";
  for (const auto& k : keys()) {
    o << "  " << k.section << "." << k.name << " (" << k.type;
    const std::string type = k.type;
    if (type == "number" || type == "integer" || type == "vec3")
      o << ", " << k.min << " to " << k.max;
    o << ", default " << k.get(defaults).dump();
    if (k.live) o << ", " << k.unit << ", live";
    o << ")\n      " << k.description << "\n";
  }
  for (const auto& c : defaults.cameras) {
    o << "  cameras." << c.id << " (object, default " << video::camera_config_json(c).dump()
      << ")\n";
  }
  o << video::camera_keys_reference();
  o << thruster_keys_reference() << perception::perception_keys_reference()
    << auth::auth_keys_reference() << alerts::alerts_keys_reference()
    << janus::janus_keys_reference();
  return o.str();
}

json config_json(const ServerConfig& cfg) {
  json j = json::object();
  for (const auto& k : keys()) j[k.section][k.name] = k.get(cfg);
  j["cameras"] = json::object();
  for (const auto& c : cfg.cameras) j["cameras"][c.id] = video::camera_config_json(c);
  j["thrusters"] = thruster_layout_json(cfg.thrusters);
  j["perception"] = perception::perception_json(cfg.perception);
  j["perception"]["known_sizes_m"] = perception::known_sizes_or_default(cfg.known_sizes_m);
  j["auth"] = auth::auth_section_json(cfg.auth);
  j["pilot"] = auth::pilot_section_json(cfg.auth);
  j["alerts"] = alerts::alerts_section_json(cfg.control);
  j["janus"] = janus::janus_section_json(cfg.janus);
  return j;
}

}  // namespace scorpion::server

namespace scorpion::server {

namespace {
const Key* live_key(const std::string& name) {
  for (const auto& k : keys()) {
    if (k.live && name == std::string(k.section) + "." + k.name) return &k;
  }
  return nullptr;
}
}  // namespace

const std::vector<ParameterSpec>& live_parameters() {
  static const std::vector<ParameterSpec> specs = [] {
    std::vector<ParameterSpec> out;
    const ServerConfig defaults;
    for (const auto& k : keys()) {
      if (!k.live) continue;
      out.push_back({std::string(k.section) + "." + k.name, k.unit, k.min, k.max, k.get(defaults),
                     k.description});
    }
    return out;
  }();
  return specs;
}

std::string set_live_parameter(const std::string& name, const json& value, ServerConfig& cfg) {
  const Key* k = live_key(name);
  if (k == nullptr) return "unknown";
  if (auto why = check(*k, value); !why.empty()) return why;
  return k->set(value, cfg);
}

json parameter_value(const std::string& name, const ServerConfig& cfg) {
  const Key* k = live_key(name);
  return k == nullptr ? json() : k->get(cfg);
}

vehicle::control::ControlTuning tuning_of(const ServerConfig& cfg) {
  vehicle::control::ControlTuning t;
  t.mapping = cfg.control.mapping;
  t.gains = cfg.control.gains;
  t.input_timeout_s = cfg.control.input_timeout_s;
  t.failsafe_disarm_s = cfg.control.failsafe_disarm_s;
  t.slew_n_per_s = cfg.allocation.slew_n_per_s;
  t.current_budget_a = cfg.allocation.current_budget_a;
  return t;
}

}  // namespace scorpion::server
