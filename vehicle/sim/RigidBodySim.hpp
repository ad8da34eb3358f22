#pragma once

#include <optional>
#include <system_error>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"
#include "vehicle/sim/HydroParams.hpp"

namespace scorpion::vehicle::sim {

// The true state of the hull: NED position of the CO, attitude body FRD -> NED, and the
// body velocity over ground nu = [u v w p q r].
struct BodyState {
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  Vector6d nu = Vector6d::Zero();
};

// The water and the ground around the vehicle.
struct Environment {
  Eigen::Vector3d current_ned = Eigen::Vector3d::Zero();  // steady water current, m/s
  double seabed_depth_m = 30;
  // Seabed contact as a stiff spring-damper on the lowest point of the hull, with smooth
  // Coulomb friction so that a grounded vehicle does not slide forever.
  double seabed_stiffness_n_m = 5000;
  double seabed_damping_ratio = 0.7;
  double seabed_friction = 0.5;
};

// Fossen's 6-DoF vehicle model, integrated with fixed-step RK4 (no clock: the caller steps it):
//   (M_RB + M_A) nu_dot + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta)
//       = tau_thrusters + tau_seabed + tau_external + M_A [d/dt nu_c],   nu_r = nu - nu_c.
// Buoyancy scales with the submerged fraction of the hull height (attitude ignored there);
// added mass and damping keep their submerged values near the surface, which over-damps a
// floating vehicle slightly but never lets it bounce forever.
class RigidBodySim {
 public:
  // Throws std::invalid_argument when the parameters or the layout are unusable.
  RigidBodySim(HydroParams params, const allocation::ThrusterLayout& layout, Environment env = {});

  void reset(const BodyState& s);
  [[nodiscard]] const BodyState& state() const { return state_; }
  [[nodiscard]] double time_s() const { return time_s_; }
  [[nodiscard]] const HydroParams& params() const { return params_; }
  [[nodiscard]] const Environment& environment() const { return env_; }
  [[nodiscard]] const allocation::Effectiveness& effectiveness() const { return b_; }

  void set_current_ned(const Eigen::Vector3d& current);
  // Per-thruster thrusts (N, layout order); the wrench B f is held until the next call.
  // Returns std::errc::invalid_argument (and keeps the old wrench) on a size mismatch.
  std::error_code set_thrusts(const allocation::ThrustVector& f);
  // An extra body-frame wrench (tether pull, disturbance tests), held until changed.
  void set_external_wrench(const Vector6d& tau) { tau_external_ = tau; }
  [[nodiscard]] const Vector6d& thruster_wrench() const { return tau_thrusters_; }

  // Advances by dt seconds with one RK4 step; the quaternion is renormalised afterwards.
  void step(double dt);

  [[nodiscard]] double submerged_fraction() const {
    return submerged_fraction_at(state_.position_ned.z());
  }
  // 0.5 nu_r^T (M_RB + M_A) nu_r: conserved without damping, restoring or thrust.
  [[nodiscard]] double kinetic_energy() const;
  // The depth of the CO at which buoyancy equals weight (the floating draft), or a
  // nothing when the vehicle is heavier than the water it displaces.
  [[nodiscard]] std::optional<double> floating_depth_m() const;

 private:
  using StateVector = Eigen::Matrix<double, 13, 1>;  // p(3), q wxyz(4), nu(6)

  [[nodiscard]] StateVector derivative(const StateVector& x) const;
  [[nodiscard]] double submerged_fraction_at(double depth_m) const;
  [[nodiscard]] Vector6d seabed_wrench(const Eigen::Vector3d& p, const Eigen::Matrix3d& r,
                                       const Eigen::Vector3d& v_body) const;
  [[nodiscard]] StateVector pack() const;
  void unpack(const StateVector& x);

  HydroParams params_;
  Environment env_;
  allocation::Effectiveness b_;
  int thruster_count_;
  Matrix6d m_rb_;
  Matrix6d m_a_;
  Matrix6d m_inv_;
  double seabed_damping_ns_m_;
  BodyState state_;
  double time_s_ = 0;
  Vector6d tau_thrusters_ = Vector6d::Zero();
  Vector6d tau_external_ = Vector6d::Zero();
};

}  // namespace scorpion::vehicle::sim
