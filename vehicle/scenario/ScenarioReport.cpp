#include "vehicle/scenario/ScenarioReport.hpp"

#include <nlohmann/json.hpp>

namespace scorpion::vehicle::scenario {

namespace {

nlohmann::json stat(const ErrorStat& e) {
  return {{"max", e.max()}, {"rms", e.rms()}, {"samples", e.count()}};
}

nlohmann::json messages(const std::vector<ScenarioReport::Message>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& m : v) a.push_back({{"t_s", m.t_s}, {"code", m.code}, {"message", m.message}});
  return a;
}

}  // namespace

nlohmann::json ScenarioReport::to_json() const {
  return {{"name", name},
          {"seed", seed},
          {"sensor_profile", sensor_profile},
          {"duration_s", duration_s},
          {"window", {{"start_s", window_start_s}, {"end_s", window_end_s}}},
          {"held_fraction", held_fraction},
          {"control_error_horizontal_m", stat(control_horizontal_m)},
          {"truth_error_horizontal_m", stat(truth_horizontal_m)},
          {"truth_mean_offset_ne_m", truth_mean_offset_ne_m},
          {"depth_error_m", stat(depth_m)},
          {"yaw_error_deg", stat(yaw_deg)},
          {"time_saturated_s", time_saturated_s},
          {"energy_j", energy_j},
          {"mean_power_w", mean_power_w},
          {"final_mode", final_mode},
          {"final_armed", final_armed},
          {"usbl_fixes", {{"accepted", usbl_accepted}, {"rejected", usbl_rejected}}},
          {"visual_frames", {{"taken", visual_frames}, {"trusted", visual_trusted_frames}}},
          {"refused_commands", messages(refused)},
          {"alerts", messages(alerts)}};
}

bool ScenarioReport::has_alert(const std::string& code) const {
  for (const auto& a : alerts) {
    if (a.code == code) return true;
  }
  return false;
}

bool ScenarioReport::was_refused(const std::string& code) const {
  for (const auto& a : refused) {
    if (a.code == code) return true;
  }
  return false;
}

}  // namespace scorpion::vehicle::scenario
