#pragma once

#include <Eigen/Geometry>

#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/control/ControlMode.hpp"
#include "vehicle/control/IncrementalThrust.hpp"
#include "vehicle/control/InputMapping.hpp"
#include "vehicle/control/Pid.hpp"
#include "vehicle/control/StationKeeper.hpp"
#include "vehicle/control/Weathervane.hpp"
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
  double depth_capture_speed = 0.05;      // m/s: depth is captured once the vehicle is this slow
  double incremental_full_scale_s = 2.0;  // incremental thrust: full stick = full capacity in this
  double mode_blend_s = 1.0;  // a mode switch blends the old wrench into the new over this
  StationKeepGains station{};
  WeathervaneGains weathervane{};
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
  bool weathervane = false;  // the held heading follows the current (station keeping)
};

// Turns the pilot's shaped sticks, the measured state and the navigation estimate into a body
// wrench, per mode: manual is thrust straight from the sticks; stabilize levels roll/pitch,
// the yaw stick is a yaw rate and the heading is held when the stick is released; depth hold
// adds a depth setpoint moved by the heave stick; station keeping adds a horizontal position
// in NED (StationKeeper) moved by the surge/sway sticks.
// constant and incremental thrust take the sticks as thrust (see IncrementalThrust) with roll
// and pitch kept level. Switching modes is bumpless: loops that keep running keep their
// integrators and loops that start take the wrench already applied; the control loop blends
// out what still differs (BumplessTransfer).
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

  // envelope: the horizontal force the thrusters can hold per body direction (weathervane).
  allocation::Wrench compute(ControlMode mode, const StickDemand& d, double gain,
                             const allocation::Wrench& capacity,
                             const allocation::HorizontalCapacity& envelope,
                             const core::VehicleState& s, const nav::NavEstimate& nav, double dt);
  void back_calculate(const allocation::Wrench& achieved, double dt);
  [[nodiscard]] const Setpoints& setpoints() const { return sp_; }
  [[nodiscard]] const ModeGains& gains() const { return g_; }
  [[nodiscard]] const StationKeeper& station_keeper() const { return station_; }
  [[nodiscard]] const Weathervane& weathervane() const { return vane_; }

  // Incremental thrust: entering holds the demand the vehicle had (bumpless); the pilot's
  // button, a mode change, disarm and the failsafes zero it.
  void hold_incremental(const allocation::Wrench& w) { incremental_.hold(w); }
  void zero_incremental() { incremental_.zero(); }
  // An automatic response moves the depth hold's setpoint (to the surface on a leak).
  void set_depth_setpoint(double depth_m) {
    sp_.depth_m = depth_m;
    sp_.depth_held = true;
  }
  [[nodiscard]] const allocation::Wrench& incremental_held() const { return incremental_.held(); }
  // An automatic manoeuvre sets the held heading for the next compute, turning at rate (fed
  // forward), in place of the weathervane; the pilot's yaw stick is the loop's business.
  void steer_heading(double heading_rad, double rate_rad_s) {
    steered_ = true;
    steer_heading_ = heading_rad;
    steer_rate_ = rate_rad_s;
  }

 private:
  void reset_gains();
  // Every mode but manual keeps roll and pitch level.
  [[nodiscard]] static bool levels(ControlMode m) { return m != ControlMode::kManual; }
  // The modes whose yaw stick is a rate and whose heading is held when it is released.
  [[nodiscard]] static bool holds_heading(ControlMode m) {
    return m == ControlMode::kStabilize || m == ControlMode::kDepthHold ||
           m == ControlMode::kStationKeep;
  }
  [[nodiscard]] static bool holds_depth(ControlMode m) {
    return m == ControlMode::kDepthHold || m == ControlMode::kStationKeep;
  }
  void depth_loop(const StickDemand& d, double gain, const core::VehicleState& s,
                  const nav::NavEstimate& nav, double dt);
  allocation::Wrench compute_constant_thrust(const StickDemand& d, double gain,
                                             const allocation::Wrench& cap,
                                             const core::VehicleState& s, double dt);
  allocation::Wrench compute_incremental_thrust(const StickDemand& d, double gain,
                                                const allocation::Wrench& cap,
                                                const core::VehicleState& s, double dt);
  // Roll and pitch PIDs to level (the thrust modes: the pilot has no roll or pitch stick).
  void level(const core::VehicleState& s, double dt, allocation::Wrench& w);

  ModeGains g_;
  Pid depth_, roll_, pitch_, yaw_rate_;
  StationKeeper station_;
  Weathervane vane_;
  Setpoints sp_;
  IncrementalThrust incremental_;
  Eigen::Quaterniond att_ = Eigen::Quaterniond::Identity();  // attitude of the last compute
  double depth_force_ned_ = 0;                               // last depth-loop output, world z
  bool depth_active_ = false, roll_active_ = false, yaw_active_ = false, station_active_ = false;
  bool steered_ = false;
  double steer_heading_ = 0, steer_rate_ = 0;
  // The last output and its mode: a loop that starts on a switch takes the wrench already
  // applied on its axis (what still differs is blended out by the control loop).
  bool have_output_ = false;
  ControlMode last_mode_ = ControlMode::kManual;
  allocation::Wrench last_w_ = allocation::Wrench::Zero();
};

}  // namespace scorpion::vehicle::control
