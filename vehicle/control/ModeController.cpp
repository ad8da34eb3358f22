#include "vehicle/control/ModeController.hpp"

#include <algorithm>
#include <cmath>

#include "vehicle/core/Euler.hpp"

namespace scorpion::vehicle::control {

namespace {
Eigen::Quaterniond quat(const core::VehicleState& s) {
  return {s.attitude_wxyz[0], s.attitude_wxyz[1], s.attitude_wxyz[2], s.attitude_wxyz[3]};
}
}  // namespace

void ModeController::reset_gains() {
  depth_.set_gains(g_.depth);
  roll_.set_gains(g_.roll);
  pitch_.set_gains(g_.pitch);
  yaw_rate_.set_gains(g_.yaw_rate);
  station_.set_gains(g_.station);
  vane_.set_gains(g_.weathervane);
}

void ModeController::capture(const core::VehicleState& s, const nav::NavEstimate& nav,
                             ControlMode mode) {
  const auto e = core::euler_zyx_from_quaternion(s.attitude_wxyz);
  const ControlMode from = last_mode_;
  const bool was = have_output_;
  sp_.depth_m = s.depth_m;
  sp_.depth_held = holds_depth(mode);
  sp_.heading_rad = e[2];
  sp_.heading_held = holds_heading(mode);
  sp_.position_held = mode == ControlMode::kStationKeep;
  incremental_.zero();
  // A loop that ran before the switch keeps its integrator; one that starts takes the
  // wrench already applied on its axis, so that it starts where the vehicle already is.
  if (!(was && levels(from))) {
    roll_.reset(was ? last_w_[3] : 0.0);
    pitch_.reset(was ? last_w_[4] : 0.0);
  }
  if (!(was && holds_heading(from))) yaw_rate_.reset(was ? last_w_[5] : 0.0);
  const Eigen::Vector3d f_ned = quat(s) * Eigen::Vector3d(last_w_[0], last_w_[1], last_w_[2]);
  if (!(was && holds_depth(from))) depth_.reset(was ? f_ned.z() : 0.0);
  if (mode == ControlMode::kStationKeep && !(was && from == ControlMode::kStationKeep)) {
    vane_.reset();
    station_.capture(nav, was ? Eigen::Vector2d(f_ned.x(), f_ned.y()) : Eigen::Vector2d::Zero());
  }
  if (mode == ControlMode::kStationKeep) {
    sp_.north_m = station_.setpoint_ne().x();
    sp_.east_m = station_.setpoint_ne().y();
  }
}

void ModeController::clear() {
  sp_ = Setpoints{};
  depth_.reset();
  roll_.reset();
  pitch_.reset();
  yaw_rate_.reset();
  station_ = StationKeeper(g_.station);
  vane_.reset();
  depth_force_ned_ = 0;
  incremental_.zero();
  have_output_ = false;
  last_w_.setZero();
}

void ModeController::depth_loop(const StickDemand& d, double gain, const core::VehicleState& s,
                                const nav::NavEstimate& nav, double dt) {
  // The heave stick moves the setpoint, kept near the vehicle so it cannot run away.
  depth_active_ = true;
  const double rate = nav.depth_rate_m_s;
  if (d.heave != 0.0) {
    sp_.depth_m = std::clamp(sp_.depth_m + gain * d.heave * g_.max_depth_rate * dt, s.depth_m - 0.5,
                             s.depth_m + 0.5);
    sp_.depth_held = false;
  } else if (!sp_.depth_held && std::abs(rate) < g_.depth_capture_speed) {
    sp_.depth_m = s.depth_m;
    sp_.depth_held = true;
  }
  depth_force_ned_ = depth_.update(sp_.depth_m - s.depth_m, rate, dt);
}

allocation::Wrench ModeController::compute(ControlMode mode, const StickDemand& d, double gain,
                                           const allocation::Wrench& cap,
                                           const allocation::HorizontalCapacity& envelope,
                                           const core::VehicleState& s, const nav::NavEstimate& nav,
                                           double dt) {
  allocation::Wrench w = allocation::Wrench::Zero();
  depth_active_ = roll_active_ = yaw_active_ = station_active_ = false;
  sp_.weathervane = false;
  att_ = quat(s);
  if (mode == ControlMode::kConstantThrust) {
    w = compute_constant_thrust(d, gain, cap, s, dt);
  } else if (mode == ControlMode::kIncrementalThrust) {
    w = compute_incremental_thrust(d, gain, cap, s, dt);
  } else if (mode == ControlMode::kManual) {
    w[0] = gain * d.surge * cap[0];
    w[1] = gain * d.sway * cap[1];
    w[2] = gain * d.heave * cap[2];
    w[5] = gain * d.yaw * cap[5];
  } else {
    const auto e = core::euler_zyx_from_quaternion(s.attitude_wxyz);
    const double r = s.rates_body[2];
    level(s, dt, w);

    // Station keeping turns the held heading into the current when the thrusters need it
    // (Weathervane); the pilot's yaw stick overrides it while deflected.
    // Its turn rate is fed forward into the yaw-rate demand, so the heading follows the
    // turning setpoint instead of lagging it by rate / heading_kp.
    double turn_rate = 0;
    if (steered_) {
      // An automatic manoeuvre (the photosphere's yaw sweep) owns the heading this cycle.
      sp_.heading_rad = steer_heading_;
      sp_.heading_held = true;
      turn_rate = steer_rate_;
      steered_ = false;
    } else if (mode == ControlMode::kStationKeep && d.yaw == 0.0 && sp_.heading_held) {
      const double turned = vane_.update(station_.integral_ne(), sp_.heading_rad, envelope, dt);
      if (dt > 0) turn_rate = core::wrap_pi(turned - sp_.heading_rad) / dt;
      sp_.heading_rad = turned;
      sp_.weathervane = vane_.engaged();
    }

    // Yaw: the stick commands a rate; released, the heading is captured and held.
    yaw_active_ = true;
    double rate_sp = 0;
    if (d.yaw != 0.0) {
      rate_sp = gain * d.yaw * g_.max_yaw_rate;
      sp_.heading_held = false;
    } else {
      if (!sp_.heading_held && std::abs(r) < 0.05) {
        sp_.heading_rad = e[2];
        sp_.heading_held = true;
      }
      if (sp_.heading_held) {
        rate_sp = std::clamp(g_.heading_kp * core::wrap_pi(sp_.heading_rad - e[2]) + turn_rate,
                             -g_.max_yaw_rate, g_.max_yaw_rate);
      }
    }
    w[5] = yaw_rate_.update(rate_sp - r, 0.0, dt);

    if (mode == ControlMode::kStabilize) {
      w[0] = gain * d.surge * cap[0];
      w[1] = gain * d.sway * cap[1];
      w[2] = gain * d.heave * cap[2];
    } else {
      depth_loop(d, gain, s, nav, dt);
      Eigen::Vector3d f_ned(0, 0, depth_force_ned_);
      Eigen::Vector3d f_stick = Eigen::Vector3d::Zero();
      if (mode == ControlMode::kStationKeep) {
        station_active_ = true;
        const Eigen::Vector2d pilot(gain * d.surge * g_.station.pilot_speed_m_s,
                                    gain * d.sway * g_.station.pilot_speed_m_s);
        const Eigen::Vector2d f = station_.compute(nav, pilot, e[2], dt);
        f_ned.x() = f.x();
        f_ned.y() = f.y();
        sp_.position_held = true;
        sp_.north_m = station_.setpoint_ne().x();
        sp_.east_m = station_.setpoint_ne().y();
      } else {
        f_stick = {gain * d.surge * cap[0], gain * d.sway * cap[1], 0};
      }
      // The held forces act along world axes; express them in the body frame.
      const Eigen::Vector3d f_body = att_.conjugate() * f_ned + f_stick;
      w[0] = f_body.x();
      w[1] = f_body.y();
      w[2] = f_body.z();
    }
  }
  last_w_ = w;
  last_mode_ = mode;
  have_output_ = true;
  return w;
}

void ModeController::level(const core::VehicleState& s, double dt, allocation::Wrench& w) {
  // Roll and pitch to zero, derivative on the measured body rates.
  const auto e = core::euler_zyx_from_quaternion(s.attitude_wxyz);
  roll_active_ = true;
  w[3] = roll_.update(-e[0], s.rates_body[0], dt);
  w[4] = pitch_.update(-e[1], s.rates_body[1], dt);
}

allocation::Wrench ModeController::compute_constant_thrust(const StickDemand& d, double gain,
                                                           const allocation::Wrench& cap,
                                                           const core::VehicleState& s, double dt) {
  // The capacity is what the allocator reports now: it shrinks when a thruster is disabled, so
  // full stick still asks for no more than the vehicle can do.
  allocation::Wrench w = allocation::Wrench::Zero();
  w[0] = gain * d.surge * cap[0];
  w[1] = gain * d.sway * cap[1];
  w[2] = gain * d.heave * cap[2];
  w[5] = gain * d.yaw * cap[5];
  sp_.depth_held = sp_.heading_held = sp_.position_held = false;
  level(s, dt, w);
  return w;
}

allocation::Wrench ModeController::compute_incremental_thrust(const StickDemand& d, double gain,
                                                              const allocation::Wrench& cap,
                                                              const core::VehicleState& s,
                                                              double dt) {
  allocation::Wrench w = incremental_.update(d, gain, cap, g_.incremental_full_scale_s, dt);
  sp_.depth_held = sp_.heading_held = sp_.position_held = false;
  level(s, dt, w);
  return w;
}

void ModeController::back_calculate(const allocation::Wrench& achieved, double dt) {
  // `achieved` is the loops' own part: the control loop has taken out its bumpless blend.
  if (roll_active_) {
    roll_.back_calculate(achieved[3], dt);
    pitch_.back_calculate(achieved[4], dt);
  }
  if (yaw_active_) yaw_rate_.back_calculate(achieved[5], dt);
  if (!depth_active_) return;
  // The held forces are world-axis forces: compare them with the achieved force in NED.
  const Eigen::Vector3d f_ned = att_ * Eigen::Vector3d(achieved[0], achieved[1], achieved[2]);
  depth_.back_calculate(f_ned.z(), dt);
  if (station_active_) station_.back_calculate({f_ned.x(), f_ned.y()}, dt);
}

}  // namespace scorpion::vehicle::control
