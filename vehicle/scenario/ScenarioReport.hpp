#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "vehicle/scenario/ErrorStat.hpp"

namespace scorpion::vehicle::scenario {

// What a scenario run measured over its evaluation window (simulated time, deterministic).
struct ScenarioReport {
  struct Message {
    double t_s = 0;
    std::string code;
    std::string message;
  };

  std::string name;
  std::uint64_t seed = 0;
  std::string sensor_profile;
  double duration_s = 0;
  double window_start_s = 0;
  double window_end_s = 0;
  double held_fraction = 0;  // of the window's cycles spent holding a position
  // Horizontal distance from the held setpoint: of the estimate (what the controller can
  // see) and of the true position (what the sea floor sees).
  ErrorStat control_horizontal_m;
  ErrorStat truth_horizontal_m;
  std::array<double, 2> truth_mean_offset_ne_m{};  // mean of truth - setpoint
  ErrorStat depth_m;            // true depth - depth setpoint, while the depth is held
  ErrorStat yaw_deg;            // true heading - heading setpoint, while the heading is held
  double time_saturated_s = 0;  // allocation missed the demand (> 1 %) or the current budget cut
  double energy_j = 0;          // integral of bus voltage x bus current
  double mean_power_w = 0;
  std::string final_mode;
  bool final_armed = false;
  std::uint32_t usbl_accepted = 0;
  std::uint32_t usbl_rejected = 0;
  std::int64_t visual_frames = 0;  // down-camera frames taken (visual profile) and trusted
  std::int64_t visual_trusted_frames = 0;
  std::vector<Message> refused;  // command results that failed
  std::vector<Message> alerts;

  [[nodiscard]] nlohmann::json to_json() const;
  [[nodiscard]] bool has_alert(const std::string& code) const;
  [[nodiscard]] bool was_refused(const std::string& code) const;
};

}  // namespace scorpion::vehicle::scenario
