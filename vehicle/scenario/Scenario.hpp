#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "vehicle/sim/SimConfig.hpp"
#include "vehicle/sim/faults/FaultSet.hpp"

namespace scorpion::vehicle::scenario {

// A scripted event at a simulated time. Sticks stay where an event put them.
struct ScenarioEvent {
  enum class Kind {
    kArm,
    kDisarm,
    kSetMode,          // mode
    kSticks,           // surge, sway, heave, yaw in [-1, 1]
    kCurrent,          // steady_ned
    kGusts,            // gust sigma / time / clip
    kThrusterFail,     // thruster: the simulated hardware dies (delivers 0)
    kThrusterRepair,   // thruster
    kThrusterDisable,  // thruster: the pilot takes it out of the allocation
    kThrusterEnable,   // thruster
    kSensor,           // sensor ("dvl" or "usbl"), working
    kUsblBias,         // ned
    kFault,            // fault, fault_params: injected as scorpiond's REST would
    kClearFault,       // fault
    kSeabed,           // texture: what the down camera sees below from now on (silt stirred up,
                       // or a featureless patch)
  };
  double t_s = 0;
  Kind kind = Kind::kArm;
  std::string mode;
  std::array<double, 4> sticks{};  // surge, sway, heave, yaw
  std::array<double, 3> vec{};     // steady_ned or ned
  double gust_sigma_m_s = 0, gust_time_s = 5, gust_clip_m_s = 0.1;
  int thruster = -1;
  std::string texture;  // kSeabed: "textured" or "bare"
  std::string sensor;
  bool working = true;
  sim::faults::FaultKind fault = sim::faults::FaultKind::kLeak;
  std::array<double, 2> fault_params{};
};

// A scripted dive (format in docs/scenarios.md).
struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  double duration_s = 60;
  double control_rate_hz = 200;
  std::string hydro_preset = "von_benzon_2022";
  std::string sensor_profile = "dvl";
  double initial_depth_m = 3;
  double initial_heading_deg = 0;
  std::array<double, 3> current_ned{};
  double gust_sigma_m_s = 0, gust_time_s = 5, gust_clip_m_s = 0.1;
  std::array<double, 3> usbl_bias_ned{};
  // The seabed: open water (30 m, out of reach of every scripted depth) unless a scenario puts
  // it within the down camera's sight; "textured" or "bare".
  double seabed_depth_m = 30;
  std::string seabed = "textured";
  double window_start_s = 0;
  double window_end_s = 60;
  double trace_hz = 10;
  std::vector<ScenarioEvent> events;  // sorted by t_s (stable)

  // The simulator this dive starts: its sea, seabed and sensors.
  [[nodiscard]] sim::SimConfig sim_config() const;
};

// A scenario file that cannot be used: the message names the field ("events[2].mode") and
// what is allowed.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Scenario parse_scenario(const nlohmann::json& j);
// Reads and parses a file; ScenarioError names the file too.
Scenario load_scenario_file(const std::string& path);

}  // namespace scorpion::vehicle::scenario
