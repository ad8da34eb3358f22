#include "vehicle/control/InputMapping.hpp"

#include <utility>

namespace scorpion::vehicle::control {

InputMapping::InputMapping(const InputMappingConfig& cfg)
    : cfg_(cfg), shaper_(cfg.dead_zone, cfg.expo) {}

StickDemand InputMapping::demand(const PilotInput& in) const {
  StickDemand d;
  // axes[3] is -1 pushed away (forward), axes[1] is -1 pushed away (up = -z in NED).
  d.surge = -shaper_.shape(in.axis(cfg_.axis_surge));
  d.sway = shaper_.shape(in.axis(cfg_.axis_sway));
  d.heave = shaper_.shape(in.axis(cfg_.axis_heave));
  d.yaw = shaper_.shape(in.axis(cfg_.axis_yaw));
  return d;
}

bool InputMapping::any_stick_deflected(const PilotInput& in) const {
  for (int a : {cfg_.axis_surge, cfg_.axis_sway, cfg_.axis_heave, cfg_.axis_yaw}) {
    if (shaper_.outside_dead_zone(in.axis(a))) return true;
  }
  return false;
}

int InputMapping::pressed_actions(const PilotInput& prev, const PilotInput& cur,
                                  ButtonActions& out) const {
  const std::pair<int, ButtonAction> table[] = {
      {cfg_.button_disarm, ButtonAction::kDisarm},  // disarm first: it must win over arm
      {cfg_.button_arm, ButtonAction::kArm},
      {cfg_.button_manual, ButtonAction::kManual},
      {cfg_.button_stabilize, ButtonAction::kStabilize},
      {cfg_.button_depth_hold, ButtonAction::kDepthHold},
      {cfg_.button_gain_up, ButtonAction::kGainUp},
      {cfg_.button_gain_down, ButtonAction::kGainDown},
      {cfg_.button_zero_thrust, ButtonAction::kZeroThrust},
      {cfg_.button_constant_thrust, ButtonAction::kConstantThrust},
      {cfg_.button_incremental_thrust, ButtonAction::kIncrementalThrust},
      {cfg_.button_station_keep, ButtonAction::kStationKeep},
  };
  int n = 0;
  for (const auto& [button, action] : table) {
    if (cur.pressed(button) && !prev.pressed(button) && n < static_cast<int>(out.size())) {
      out[static_cast<std::size_t>(n++)] = action;
    }
  }
  return n;
}

}  // namespace scorpion::vehicle::control
