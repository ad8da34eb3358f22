#pragma once

#include <Eigen/Core>

#include "vehicle/control/Pid.hpp"
#include "vehicle/nav/NavEstimate.hpp"

namespace scorpion::vehicle::control {

struct StationKeepGains {
  double position_kp = 3.0;      // m/s of velocity demand per m of position error
  double max_speed_m_s = 0.5;    // limit of the velocity demand (pilot + position loop)
  double max_accel_m_s2 = 0.25;  // rate limit of the velocity demand
  // Velocity loop, N per m/s (kd: N per m/s^2 on the filtered measured acceleration).
  PidGains velocity{300.0, 250.0, 4.0, 100.0, 0.0, 2.0};
  double accel_filter_hz = 1.5;  // low-pass on the differentiated velocity
  double pilot_speed_m_s = 0.4;  // body velocity at full stick (times the stick gain)
  double leash_m = 1.0;          // the held setpoint stays this close to the estimate
  // When the thrusters fall short, the force demand keeps its direction and shrinks to what
  // they delivered along it (plus this margin), instead of asking the allocator for a force
  // it can only approximate in another direction; it grows back at limit_recovery_n_per_s.
  double limit_margin = 0.05;
  double limit_recovery_n_per_s = 100;
};

// Horizontal station keeping in NED, cascaded: position error -> velocity demand (P, plus the
// pilot's stick velocity as feed-forward, limited in speed and rate-limited in acceleration)
// -> velocity PID -> NED force, derivative on the measured velocity (filtered), integrators
// in output units with back-calculation from the force the thrusters achieved. The sticks
// command a body velocity, which moves the held setpoint. Pure: no clock, no allocation.
class StationKeeper {
 public:
  explicit StationKeeper(const StationKeepGains& g = {});

  void set_gains(const StationKeepGains& g);
  // Holds where the estimate is now; the velocity demand starts at the measured velocity
  // and the integrators at force_ned (the force already applied), so engaging does not kick.
  void capture(const nav::NavEstimate& est, const Eigen::Vector2d& force_ned);
  // The NED horizontal force (N) for this cycle; pilot_body is the stick velocity demand in
  // body x, y (m/s), yaw the measured heading.
  Eigen::Vector2d compute(const nav::NavEstimate& est, const Eigen::Vector2d& pilot_body,
                          double yaw, double dt);
  // The part of the last force the thrusters delivered, in NED.
  void back_calculate(const Eigen::Vector2d& achieved_ned, double dt);

  [[nodiscard]] const Eigen::Vector2d& setpoint_ne() const { return setpoint_; }
  [[nodiscard]] const Eigen::Vector2d& velocity_demand_ne() const { return v_demand_; }
  [[nodiscard]] bool captured() const { return captured_; }
  [[nodiscard]] Eigen::Vector2d integral_ne() const {
    return {north_.integral_output(), east_.integral_output()};
  }

 private:
  StationKeepGains g_;
  Pid north_, east_;
  bool captured_ = false;
  Eigen::Vector2d setpoint_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_demand_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_v_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel_ = Eigen::Vector2d::Zero();  // filtered measured acceleration
  Eigen::Vector2d last_force_ = Eigen::Vector2d::Zero();
  double force_limit_ = 1e9;  // N, the norm the demand may have (see limit_margin)
};

}  // namespace scorpion::vehicle::control
