#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vehicle/core/VehicleState.hpp"
#include "vehicle/nav/NavEstimate.hpp"

namespace scorpion::vehicle::nav {

struct NavConfig {
  // Dead reckoning stops being trusted when the DVL has been silent this long.
  double dvl_timeout_s = 1.0;
  // Uncertainty growth per DVL interval: the DVL's white noise integrated, its scale error
  // on the distance travelled, and a random-walk floor for what the model leaves out
  // (heading noise, current-induced errors); the floor also sets how fast fixes pull.
  double dvl_sigma_m_s = 0.005;
  double dvl_scale_sigma = 0.01;
  double random_walk_m_per_sqrt_s = 0.005;
  double usbl_sigma_m = 0.1;
  // Innovation gate: normalised innovation squared of the horizontal fix (chi-square, 2
  // degrees of freedom; 13.8 rejects 0.1 % of good fixes).
  double usbl_gate = 13.8;
  // After this many rejections in a row the estimate, not the fixes, is taken to be wrong.
  int usbl_reacquire_after = 6;
  // Visual odometry (the down camera) as the dead-reckoning source when there is no DVL: its
  // positions are differenced into steps; the noise of a step's velocity, the scale error
  // (altitude), how long it may stay silent, and its share of the velocity innovation (smaller
  // than the DVL's: a 10 Hz position difference is a noisier velocity).
  double visual_sigma_m_s = 0.02;
  double visual_scale_sigma = 0.02;
  double visual_timeout_s = 0.5;
  double visual_velocity_gain = 0.2;
  double visual_current_gain = 0.1;
  // Past this 1-sigma the estimate is reported invalid.
  double max_sigma_m = 2.0;
  // Velocity between DVL measurements: predicted from the force the thrusters apply (first-
  // order lag of the allocator's achieved force) against the hull's drag relative to an
  // estimated water current, and corrected at each DVL measurement against the prediction for
  // the measurement's own time (velocity and current share the innovation). The hull figures
  // are nominal (body x, y: the von Benzon 2022 identification scaled to 17.6 kg, as a real
  // vehicle's system identification would give them); the current estimate absorbs the rest.
  std::array<double, 2> model_mass_kg{25.9, 26.8};          // rigid body + added mass
  std::array<double, 2> model_linear_damping{17.9, 0.0};    // N s/m
  std::array<double, 2> model_quadratic_damping{184, 283};  // N s^2/m^2
  double thruster_lag_s = 0.15;
  double velocity_gain = 0.5;  // share of the DVL innovation taken by the velocity
  double current_gain = 0.5;   // share taken by the current estimate
  // The reported velocity and position blend each DVL correction in over this time instead
  // of stepping, so that the controllers do not kick the thrusters at the DVL's 8 Hz.
  double correction_blend_s = 0.03;
  // Depth tracking filter: natural frequency and damping of x'' from the depth samples.
  double depth_filter_hz = 1.0;
  double depth_filter_damping = 0.8;

  // Throws std::invalid_argument naming the field when a value is unusable.
  void validate() const;
};

// Navigation from the sensors, never the truth: horizontal position dead-reckoned from DVL
// velocity rotated by the attitude measured when the DVL measured it (or, without a DVL, from the
// steps of the down camera's visual odometry), integrated from each
// DVL measurement's own time (so its latency costs nothing but extrapolation), and USBL fixes
// fused as a delayed state: the fix is compared with the estimate at the fix's time
// (interpolated from a short history), gated on the innovation, and the correction shifts
// the whole history. A scalar Kalman variance per horizontal axis gives the uncertainty.
// Pure and allocation-free: fixed-size rings, no clock (time comes with the state).
class NavEstimator {
 public:
  explicit NavEstimator(const NavConfig& cfg = {});

  // Starts again at the origin (the start point) with no history.
  void reset();
  // One control cycle's sensors and the horizontal force the allocator planned in the last
  // cycle (N, NED; zero when neutral); returns the new estimate.
  const NavEstimate& update(const core::VehicleState& s,
                            const Eigen::Vector2d& force_ne = Eigen::Vector2d::Zero());
  [[nodiscard]] const NavEstimate& estimate() const { return est_; }
  [[nodiscard]] const NavConfig& config() const { return cfg_; }

 private:
  struct Stamped2 {
    std::int64_t t_ns = 0;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
  };
  struct StampedQ {
    std::int64_t t_ns = 0;
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  };

  void on_dvl(const core::VehicleState& s);
  void on_visual(const core::VehicleState& s);
  // One dead-reckoning measurement: the velocity v_new (NED) at t_ns and the step travelled
  // since the last one (trapezoid of the velocities when step is null); t_velocity_ns is when
  // the velocity holds (the middle of the interval for a position difference).
  void dead_reckon(std::int64_t t_ns, const Eigen::Vector2d& v_new, const Eigen::Vector2d* step,
                   double sigma_m_s, double scale_sigma, std::int64_t t_velocity_ns,
                   double velocity_gain, double current_gain);
  void on_usbl(const core::VehicleState& s);
  void update_depth(const core::VehicleState& s, double dt);
  void predict_velocity(const Eigen::Vector2d& force_ne, double yaw, double dt);
  [[nodiscard]] Eigen::Quaterniond attitude_at(std::int64_t t_ns) const;
  // Dead-reckoned position (before fix corrections) at t_ns; false if t_ns is older than
  // the history.
  [[nodiscard]] bool raw_at(std::int64_t t_ns, Eigen::Vector2d& out) const;

  NavConfig cfg_;
  NavEstimate est_{};
  std::array<StampedQ, 128> attitude_ring_{};
  int attitude_count_ = 0;
  int attitude_head_ = 0;  // next slot to write
  std::array<Stamped2, 32> anchor_ring_{};
  int anchor_count_ = 0;
  int anchor_head_ = 0;
  // The dead-reckoning source (DVL, or the camera without one): have_dvl_ and dvl_t_ns_ are
  // its, whichever it is.
  bool have_dvl_ = false;
  bool visual_source_ = false;  // the newest step came from the camera
  std::int64_t dvl_t_ns_ = 0;   // newest DVL measurement time
  bool have_visual_ = false;
  std::int64_t visual_t_ns_ = 0;
  Eigen::Vector2d visual_last_ = Eigen::Vector2d::Zero();  // newest odometry position
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();       // raw position at dvl_t_ns_
  Eigen::Vector2d v_ne_ = Eigen::Vector2d::Zero();         // newest DVL velocity in NED
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();       // sum of fix corrections
  double var_ = 0;                                         // per-axis variance, m^2
  std::int64_t usbl_t_ns_ = 0;
  int usbl_rejected_in_row_ = 0;
  // Velocity predictor and its recent history (to compare a late DVL measurement with).
  std::array<Stamped2, 64> velocity_ring_{};
  int velocity_count_ = 0;
  int velocity_head_ = 0;
  Eigen::Vector2d v_hat_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d current_ = Eigen::Vector2d::Zero();  // estimated water current, NED
  Eigen::Vector2d force_lag_ = Eigen::Vector2d::Zero();
  // What of the last corrections is still being blended in (subtracted from the output).
  Eigen::Vector2d blend_v_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d blend_p_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_p_ = Eigen::Vector2d::Zero();
  bool have_last_p_ = false;
  bool have_depth_ = false;
  std::int64_t last_t_ns_ = 0;
  double depth_ = 0;
  double depth_rate_ = 0;
};

}  // namespace scorpion::vehicle::nav
