#pragma once

#include <Eigen/Geometry>

#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/control/ControlMode.hpp"
#include "vehicle/control/InputMapping.hpp"
#include "vehicle/control/Pid.hpp"
#include "vehicle/control/StationKeeper.hpp"
#include "vehicle/core/VehicleState.hpp"
#include "vehicle/nav/NavEstimate.hpp"

namespace scorpion::vehicle::control {

struct ModeGains {
  PidGains depth{150.0, 30.0, 90.0, 40.0, 0.0, 2.0};  // N per m, N per m s, N per m/s
  PidGains roll{14.0, 1.0, 3.0, 2.0, 0.0, 2.0};       // N m per rad
  PidGains pitch{14.0, 1.0, 3.0, 2.0, 0.0, 2.0};
  PidGains yaw_rate{8.0, 2.0, 0.0, 3.0, 0.0, 2.0};  // N m per rad/s
  double heading_kp = 1.5;                          // rad/s of yaw rate per rad of heading error
  double max_yaw_rate = 1.0;                        // rad/s at full stick
  double max_depth_rate = 0.5;                      // m/s at full stick (depth hold)
  double depth_capture_speed = 0.05;  // m/s: depth is captured once the vehicle is this slow
  StationKeepGains station{};
  // On a mode switch the old wrench fades into the new one over this time (bumpless).
  double transition_s = 1.0;
};

// What a mode holds, for telemetry and for bumpless switching.
struct Setpoints {
  bool depth_held = false;
  double depth_m = 0;
  bool heading_held = false;
  double heading_rad = 0;
  bool position_held = false;
  double north_m = 0;
  double east_m = 0;
};

// Turns the pilot's shaped sticks, the measured state and the navigation estimate into a body
// wrench, per mode: manual is thrust straight from the sticks; stabilize levels roll/pitch,
// the yaw stick is a yaw rate and the heading is held when the stick is released; depth hold
// adds a depth setpoint moved by the heave stick; station keeping adds a horizontal position
// in NED (StationKeeper) moved by the surge/sway sticks.
// Switching modes is bumpless: loops that keep running keep their integrators, loops that
// start take the wrench already applied, and what still differs fades out over transition_s.
class ModeController {
 public:
  explicit ModeController(const ModeGains& g = {}) : g_(g) { reset_gains(); }

  void set_gains(const ModeGains& g) {
    g_ = g;
    reset_gains();
  }
  // Starts the mode's holds from the measured state (on arming and on a mode change).
  void capture(const core::VehicleState& s, const nav::NavEstimate& nav, ControlMode mode);
  void clear();

  allocation::Wrench compute(ControlMode mode, const StickDemand& d, double gain,
                             const allocation::Wrench& capacity, const core::VehicleState& s,
                             const nav::NavEstimate& nav, double dt);
  void back_calculate(const allocation::Wrench& achieved, double dt);
  [[nodiscard]] const Setpoints& setpoints() const { return sp_; }
  [[nodiscard]] const StationKeeper& station_keeper() const { return station_; }

 private:
  void reset_gains();
  [[nodiscard]] static bool levels(ControlMode m) { return m != ControlMode::kManual; }
  [[nodiscard]] static bool holds_depth(ControlMode m) {
    return m == ControlMode::kDepthHold || m == ControlMode::kStationKeep;
  }
  void depth_loop(const StickDemand& d, double gain, const core::VehicleState& s,
                  const nav::NavEstimate& nav, double dt);

  ModeGains g_;
  Pid depth_, roll_, pitch_, yaw_rate_;
  StationKeeper station_;
  Setpoints sp_;
  Eigen::Quaterniond att_ = Eigen::Quaterniond::Identity();  // attitude of the last compute
  double depth_force_ned_ = 0;                               // last depth-loop output, world z
  bool depth_active_ = false, roll_active_ = false, yaw_active_ = false, station_active_ = false;
  // Bumpless transfer.
  bool have_output_ = false;
  ControlMode last_mode_ = ControlMode::kManual;
  allocation::Wrench last_w_ = allocation::Wrench::Zero();
  bool fade_pending_ = false;
  double fade_ = 0;
  allocation::Wrench fade_delta_ = allocation::Wrench::Zero();
  allocation::Wrench fade_part_ = allocation::Wrench::Zero();
};

}  // namespace scorpion::vehicle::control
