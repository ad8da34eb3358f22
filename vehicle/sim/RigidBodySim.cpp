#include "vehicle/sim/RigidBodySim.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace scorpion::vehicle::sim {

namespace {

// Coriolis-centripetal forces C(nu) nu of a symmetric mass matrix M in Kirchhoff's form
// (Fossen 2011, Thm 3.2): with a = M11 v + M12 w and b = M21 v + M22 w,
// C(nu) nu = [w x a; v x a + w x b]. It is skew-symmetric, so it never creates energy.
Vector6d coriolis(const Matrix6d& m, const Vector6d& nu) {
  const Eigen::Vector3d v = nu.head<3>();
  const Eigen::Vector3d w = nu.tail<3>();
  const Eigen::Vector3d a = m.topRows<3>() * nu;
  const Eigen::Vector3d b = m.bottomRows<3>() * nu;
  Vector6d c;
  c.head<3>() = w.cross(a);
  c.tail<3>() = v.cross(a) + w.cross(b);
  return c;
}

}  // namespace

RigidBodySim::RigidBodySim(HydroParams params, const allocation::ThrusterLayout& layout,
                           Environment env)
    : params_(std::move(params)), env_(env) {
  params_.validate();
  layout.validate();
  if (!(env_.seabed_depth_m > params_.hull_height_m) || !std::isfinite(env_.seabed_depth_m)) {
    throw std::invalid_argument(
        "environment: seabed_depth_m = " + std::to_string(env_.seabed_depth_m) +
        " must be finite and deeper than the hull height");
  }
  if (!(env_.seabed_stiffness_n_m > 0) || !(env_.seabed_damping_ratio >= 0) ||
      !(env_.seabed_friction >= 0)) {
    throw std::invalid_argument(
        "environment: seabed stiffness must be > 0, damping ratio and friction >= 0");
  }
  if (!env_.current_ned.allFinite()) {
    throw std::invalid_argument("environment: current_ned must be finite");
  }
  b_ = allocation::effectiveness_matrix(layout);
  thruster_count_ = layout.size();
  m_rb_ = params_.rigid_body_mass_matrix();
  m_a_ = params_.added_mass_matrix();
  m_inv_ = (m_rb_ + m_a_).inverse();
  const double heave_mass = params_.mass_kg + params_.added_mass[2];
  seabed_damping_ns_m_ =
      2 * env_.seabed_damping_ratio * std::sqrt(env_.seabed_stiffness_n_m * heave_mass);
}

void RigidBodySim::reset(const BodyState& s) {
  state_ = s;
  state_.attitude.normalize();
  time_s_ = 0;
}

void RigidBodySim::set_current_ned(const Eigen::Vector3d& current) {
  env_.current_ned = current;
}

std::error_code RigidBodySim::set_thrusts(const allocation::ThrustVector& f) {
  if (f.size() != thruster_count_) return std::make_error_code(std::errc::invalid_argument);
  tau_thrusters_ = b_ * f;
  return {};
}

double RigidBodySim::submerged_fraction_at(double depth_m) const {
  const double h = params_.hull_height_m;
  return std::clamp((depth_m + 0.5 * h) / h, 0.0, 1.0);
}

std::optional<double> RigidBodySim::floating_depth_m() const {
  if (params_.buoyancy_n <= params_.weight_n()) return std::nullopt;
  const double h = params_.hull_height_m;
  return params_.weight_n() / params_.buoyancy_n * h - 0.5 * h;
}

double RigidBodySim::kinetic_energy() const {
  Vector6d nu_r = state_.nu;
  nu_r.head<3>() -= state_.attitude.toRotationMatrix().transpose() * env_.current_ned;
  return 0.5 * nu_r.dot((m_rb_ + m_a_) * nu_r);
}

Vector6d RigidBodySim::seabed_wrench(const Eigen::Vector3d& p, const Eigen::Matrix3d& r,
                                     const Eigen::Vector3d& v_body) const {
  Vector6d tau = Vector6d::Zero();
  const double penetration = p.z() + 0.5 * params_.hull_height_m - env_.seabed_depth_m;
  if (penetration <= 0) return tau;
  const Eigen::Vector3d v_ned = r * v_body;
  // The ground pushes but never pulls.
  const double normal =
      std::max(0.0, env_.seabed_stiffness_n_m * penetration + seabed_damping_ns_m_ * v_ned.z());
  // Smoothed Coulomb friction: full strength above about 1 cm/s of sliding.
  constexpr double kSlideEps = 0.01;
  const Eigen::Vector2d v_t(v_ned.x(), v_ned.y());
  const Eigen::Vector2d f_t =
      -env_.seabed_friction * normal * v_t / std::sqrt(v_t.squaredNorm() + kSlideEps * kSlideEps);
  const Eigen::Vector3d f_ned(f_t.x(), f_t.y(), -normal);
  // Applied at the CO: the contact moment is left out, the restoring moment dominates.
  tau.head<3>() = r.transpose() * f_ned;
  return tau;
}

RigidBodySim::StateVector RigidBodySim::derivative(const StateVector& x) const {
  const Eigen::Vector3d p = x.segment<3>(0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized();
  const Vector6d nu = x.segment<6>(7);
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const Eigen::Vector3d v = nu.head<3>();
  const Eigen::Vector3d w = nu.tail<3>();

  // The current is steady in NED, so in the body it turns with the hull: d/dt (R^T v_c) = v_c x w.
  const Eigen::Vector3d v_c = r.transpose() * env_.current_ned;
  Vector6d nu_r = nu;
  nu_r.head<3>() -= v_c;
  Vector6d nu_c_dot = Vector6d::Zero();
  nu_c_dot.head<3>() = v_c.cross(w);

  // Restoring forces: weight at the CG, buoyancy (scaled by the submerged part) at the CB.
  const Eigen::Vector3d f_g = r.transpose() * Eigen::Vector3d(0, 0, params_.weight_n());
  const Eigen::Vector3d f_b =
      r.transpose() * Eigen::Vector3d(0, 0, -params_.buoyancy_n * submerged_fraction_at(p.z()));
  Vector6d restoring;
  restoring.head<3>() = f_g + f_b;
  restoring.tail<3>() = params_.r_g_m.cross(f_g) + params_.r_b_m.cross(f_b);

  const Vector6d damping =
      params_.linear_damping.cwiseProduct(nu_r) +
      params_.quadratic_damping.cwiseProduct(nu_r.cwiseAbs().cwiseProduct(nu_r));

  const Vector6d rhs = tau_thrusters_ + tau_external_ + seabed_wrench(p, r, v) + restoring -
                       coriolis(m_rb_, nu) - coriolis(m_a_, nu_r) - damping + m_a_ * nu_c_dot;

  StateVector dx;
  dx.segment<3>(0) = r * v;
  // q_dot = 0.5 q (x) (0, w)
  const Eigen::Vector3d qv(q.x(), q.y(), q.z());
  dx[3] = -0.5 * qv.dot(w);
  dx.segment<3>(4) = 0.5 * (q.w() * w + qv.cross(w));
  dx.segment<6>(7) = m_inv_ * rhs;
  return dx;
}

RigidBodySim::StateVector RigidBodySim::pack() const {
  StateVector x;
  x.segment<3>(0) = state_.position_ned;
  x[3] = state_.attitude.w();
  x[4] = state_.attitude.x();
  x[5] = state_.attitude.y();
  x[6] = state_.attitude.z();
  x.segment<6>(7) = state_.nu;
  return x;
}

void RigidBodySim::unpack(const StateVector& x) {
  state_.position_ned = x.segment<3>(0);
  state_.attitude = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized();
  state_.nu = x.segment<6>(7);
}

void RigidBodySim::step(double dt) {
  const StateVector x = pack();
  const StateVector k1 = derivative(x);
  const StateVector k2 = derivative(x + 0.5 * dt * k1);
  const StateVector k3 = derivative(x + 0.5 * dt * k2);
  const StateVector k4 = derivative(x + dt * k3);
  unpack(x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4));
  time_s_ += dt;
}

}  // namespace scorpion::vehicle::sim
