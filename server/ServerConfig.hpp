#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/auth/AuthConfig.hpp"
#include "server/janus/JanusConfig.hpp"
#include "server/perception/PerceptionConfig.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"
#include "vehicle/backend/BackendKind.hpp"
#include "vehicle/control/AllocationStage.hpp"
#include "vehicle/control/ControlLoopConfig.hpp"
#include "vehicle/control/ControlTuning.hpp"
#include "vehicle/media/capture/CameraConfig.hpp"
#include "vehicle/sim/SimConfig.hpp"

namespace scorpion::server {

// Everything scorpiond can be told, from the config file and the command line. Every key is
// declared once in ServerConfig.cpp with its type, range, default and description; the same
// table validates the file and prints `scorpiond --help-config`.
struct ServerConfig {
  std::string listen = "127.0.0.1";
  int port = 8080;       // 0 = any free port (printed at start)
  std::string web_root;  // empty = the console built into this checkout / package
  vehicle::backend::BackendKind backend = vehicle::backend::BackendKind::kSim;
  double telemetry_hz = 20;        // 1-50
  double ws_idle_timeout_s = 1.5;  // a WebSocket silent this long (pings unanswered) is closed
  std::size_t ws_backlog_messages =
      256;  // reliable messages queued for one client before it is cut
  std::size_t ws_backlog_bytes = 1 << 20;
  // Per /ws client: messages a second (a token bucket) and the burst above it; past them a
  // message is refused with rate_limited and the socket stays open.
  double ws_rate_limit = 200;
  double ws_rate_burst = 400;
  int max_clients = 64;  // open /ws sessions; one more upgrade is refused with 503
  // WebRTC and recording (server/webrtc, server/recording)
  std::string webrtc_ice_addresses;          // comma-separated; empty = every up interface
  std::string webrtc_ice_loopback = "auto";  // auto: 127.0.0.1 only when nothing else; always
  std::string recording_dir = "recordings";
  // The cameras' calibration files, <id>.yml (scorpion calibrate); empty = none used.
  std::string calibration_dir = "calibration";
  // The photospheres (server/photosphere): their folder, and the picture's width at most.
  std::string photosphere_dir = "photospheres";
  int photosphere_max_width = 4096;
  std::string webrtc_test_camera;  // id of an extra test-pattern camera (benches, tests)
  // The mission log (server/missionlog): one folder per dive under mission_log_dir. A dive
  // opens when the vehicle is armed (start "arm"), or at start-up too ("always"; "off": none),
  // and closes end_after_disarm_s after a disarm; a file past rotate_mb goes on in a new one.
  std::string mission_log_dir = "logs";
  std::string mission_log_start = "arm";
  double mission_log_telemetry_hz = 10;
  double mission_log_end_after_disarm_s = 30;
  double mission_log_rotate_mb = 64;
  // The `mavlink` section: the Pixhawk's link and scorpiond as its ground station (used when
  // backend is ardusub).
  std::string mavlink_url = "serial:/dev/ttyACM0:115200";
  int mavlink_sysid = 255;
  int mavlink_compid = 190;
  double mavlink_manual_control_hz = 40;
  double mavlink_link_timeout_s = 3;
  double water_density_kg_m3 = 997;
  // The `sim` section: the built-in simulator (used when backend is sim).
  vehicle::sim::SimConfig sim{};
  vehicle::control::ControlLoopConfig control{};
  vehicle::control::AllocationStage::Config allocation{};
  // Thrusters: the `thrusters` section, in output order (server/ThrusterLayoutJson.cpp).
  vehicle::allocation::ThrusterLayout thrusters = vehicle::allocation::vectored_6dof_layout();
  // Cameras: the `cameras` section, one object per camera id (server/video/CameraJson.cpp).
  std::vector<vehicle::media::capture::CameraConfig> cameras =
      vehicle::media::capture::default_cameras();
  // Perception: the `perception` section, per camera id (server/perception/PerceptionConfig).
  perception::PerceptionConfig perception;
  // `perception.known_sizes_m`: sizes by class that detections are ranged from; none given:
  // the simulator's markers (perception::known_sizes_or_default).
  std::optional<vehicle::measure::KnownSizes> known_sizes_m;
  // Accounts and the pilot lease: the `auth` and `pilot` sections (server/auth/AuthConfig).
  auth::AuthConfig auth;
  // The topside Janus the cameras are pushed to: the `janus` section (server/janus/JanusConfig).
  janus::JanusConfig janus;
  // Not a key: the --config file this configuration came from ("" = none). Parameters changed
  // while running are written back to it.
  std::string config_file;
};

// A live key: a parameter the pilot may change while scorpiond runs (GET/PUT /parameters).
struct ParameterSpec {
  std::string name;  // "section.key", as in the config file
  std::string unit;
  double min = 0;
  double max = 0;
  nlohmann::json default_value;
  std::string description;
};

// Loads a JSON config file over the defaults. Throws std::runtime_error naming the file,
// the key, the value and what is allowed; an unknown key is an error too.
void load_config_file(const std::string& path, ServerConfig& cfg);
void apply_config_json(const nlohmann::json& j, ServerConfig& cfg, const std::string& origin);
// The documented table of keys (for --help-config and docs).
std::string config_reference();
// The effective configuration as JSON (GET /api/v1/config).
nlohmann::json config_json(const ServerConfig& cfg);

// Every live key, in declaration order.
const std::vector<ParameterSpec>& live_parameters();
// Sets a live key on cfg after its type and range check. Returns "" or why not, in the words
// of the config file's errors ("allowed 0 to 0.5"); "unknown" when name is not a live key.
std::string set_live_parameter(const std::string& name, const nlohmann::json& value,
                               ServerConfig& cfg);
nlohmann::json parameter_value(const std::string& name, const ServerConfig& cfg);
// What the control loop takes while running, from the configuration.
vehicle::control::ControlTuning tuning_of(const ServerConfig& cfg);

}  // namespace scorpion::server
