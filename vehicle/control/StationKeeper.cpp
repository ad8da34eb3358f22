#include "vehicle/control/StationKeeper.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scorpion::vehicle::control {

namespace {

Eigen::Vector2d limit_norm(const Eigen::Vector2d& v, double max) {
  const double n = v.norm();
  return n > max && n > 0 ? Eigen::Vector2d(v * (max / n)) : v;
}

}  // namespace

StationKeeper::StationKeeper(const StationKeepGains& g) {
  set_gains(g);
}

void StationKeeper::set_gains(const StationKeepGains& g) {
  g_ = g;
  north_.set_gains(g.velocity);
  east_.set_gains(g.velocity);
}

void StationKeeper::capture(const nav::NavEstimate& est, const Eigen::Vector2d& force_ned) {
  captured_ = true;
  setpoint_ = {est.position_ned[0], est.position_ned[1]};
  v_demand_ = {est.velocity_ned[0], est.velocity_ned[1]};
  last_v_ = v_demand_;
  accel_.setZero();
  last_force_ = force_ned;
  force_limit_ = 1e9;
  north_.reset(force_ned.x());
  east_.reset(force_ned.y());
}

Eigen::Vector2d StationKeeper::compute(const nav::NavEstimate& est,
                                       const Eigen::Vector2d& pilot_body, double yaw, double dt) {
  const Eigen::Vector2d p(est.position_ned[0], est.position_ned[1]);
  const Eigen::Vector2d v(est.velocity_ned[0], est.velocity_ned[1]);
  if (!captured_) capture(est, Eigen::Vector2d::Zero());

  // The pilot flies a body velocity; in NED it moves the setpoint, which stays on a leash.
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d pilot_ne(c * pilot_body.x() - s * pilot_body.y(),
                                 s * pilot_body.x() + c * pilot_body.y());
  setpoint_ += pilot_ne * dt;
  const Eigen::Vector2d from_p = setpoint_ - p;
  if (from_p.norm() > g_.leash_m) setpoint_ = p + from_p * (g_.leash_m / from_p.norm());

  // Velocity demand: position P plus the pilot's feed-forward, limited, then rate-limited.
  const Eigen::Vector2d wanted =
      limit_norm(g_.position_kp * (setpoint_ - p) + pilot_ne, g_.max_speed_m_s);
  v_demand_ += limit_norm(wanted - v_demand_, g_.max_accel_m_s2 * dt);

  // Derivative on the measurement, low-passed: the DVL's velocity is noisy and comes at 8 Hz.
  if (dt > 0) {
    const double a = 1 - std::exp(-2 * std::numbers::pi * g_.accel_filter_hz * dt);
    accel_ += a * ((v - last_v_) / dt - accel_);
  }
  last_v_ = v;

  const Eigen::Vector2d err = v_demand_ - v;
  last_force_ = {north_.update(err.x(), accel_.x(), dt), east_.update(err.y(), accel_.y(), dt)};
  last_force_ = limit_norm(last_force_, force_limit_);
  return last_force_;
}

void StationKeeper::back_calculate(const Eigen::Vector2d& achieved_ned, double dt) {
  const double demand = last_force_.norm();
  const double along = demand > 0 ? achieved_ned.dot(last_force_) / demand : 0.0;
  if (demand > 1.0 && along < (1 - g_.limit_margin) * demand) {
    force_limit_ = std::max(1.0, (1 + g_.limit_margin) * along);
  } else {
    force_limit_ = std::min(1e9, std::max(force_limit_, demand) + g_.limit_recovery_n_per_s * dt);
  }
  north_.back_calculate(achieved_ned.x(), dt);
  east_.back_calculate(achieved_ned.y(), dt);
}

}  // namespace scorpion::vehicle::control
