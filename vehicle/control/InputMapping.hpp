#pragma once

#include <array>

#include "vehicle/control/PilotInput.hpp"
#include "vehicle/control/StickShaper.hpp"

namespace scorpion::vehicle::control {

// Which gamepad axis and button does what. Defaults follow docs/architecture.md
// (W3C standard mapping; axes[1] and axes[3] read -1 when pushed away).
struct InputMappingConfig {
  int axis_surge = 3;  // right stick Y, away = forward
  int axis_sway = 2;   // right stick X, right = starboard
  int axis_heave = 1;  // left stick Y, away = up
  int axis_yaw = 0;    // left stick X, right = clockwise seen from above
  int button_arm = 9;
  int button_disarm = 8;
  int button_manual = 0;
  int button_stabilize = 1;
  int button_depth_hold = 2;
  int button_gain_up = 12;
  int button_gain_down = 13;
  int button_zero_thrust = 3;         // Y: incremental thrust lets go of what it holds
  int button_constant_thrust = 4;     // left bumper
  int button_incremental_thrust = 5;  // right bumper
  int button_station_keep = 11;       // right stick press
  double dead_zone = 0.08;
  double expo = 0.3;
};

// The pilot's demand on the body axes, each in [-1, 1] after dead zone and expo:
// surge +forward, sway +right, heave +down (NED), yaw +clockwise.
struct StickDemand {
  double surge = 0;
  double sway = 0;
  double heave = 0;
  double yaw = 0;
};

enum class ButtonAction {
  kNone,
  kArm,
  kDisarm,
  kManual,
  kStabilize,
  kDepthHold,
  kGainUp,
  kGainDown,
  kZeroThrust,
  kConstantThrust,
  kIncrementalThrust,
  kStationKeep,
};

// Room for every action of one snapshot (each button at most once).
using ButtonActions = std::array<ButtonAction, 12>;

class InputMapping {
 public:
  explicit InputMapping(const InputMappingConfig& cfg = {});

  [[nodiscard]] StickDemand demand(const PilotInput& in) const;
  // True when any mapped stick is outside its dead zone (arming is refused then).
  [[nodiscard]] const InputMappingConfig& config() const { return cfg_; }
  [[nodiscard]] bool any_stick_deflected(const PilotInput& in) const;
  // Actions for buttons that went down between prev and cur (rising edges), in a fixed order.
  int pressed_actions(const PilotInput& prev, const PilotInput& cur, ButtonActions& out) const;

 private:
  InputMappingConfig cfg_;
  StickShaper shaper_;
};

}  // namespace scorpion::vehicle::control
