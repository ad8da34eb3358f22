#include "vehicle/backend/SimBackend.hpp"

#include <cmath>
#include <stdexcept>

#include "vehicle/core/Euler.hpp"
#include "vehicle/sim/SensorProfiles.hpp"

namespace scorpion::vehicle::backend {

namespace {

sim::Environment environment_from(const sim::SimConfig& c) {
  sim::Environment env;
  env.current_ned = {c.current_ned[0], c.current_ned[1], c.current_ned[2]};
  env.seabed_depth_m = c.seabed_depth_m;
  return env;
}

sim::ThrusterModelConfig thruster_config_from(const sim::SimConfig& c) {
  sim::ThrusterModelConfig t;
  t.supply_voltage_v = c.bus_voltage_v;
  t.source_resistance_ohm = c.source_resistance_ohm;
  return t;
}

sim::SensorConfig sensor_config_from(const sim::SimConfig& c) {
  sim::SensorConfig s = sim::sensor_profile(c.sensor_profile, c.seed);
  s.usbl_bias_ned = {c.usbl_bias_ned[0], c.usbl_bias_ned[1], c.usbl_bias_ned[2]};
  return s;
}

sim::CurrentConfig current_config_from(const sim::SimConfig& c) {
  sim::CurrentConfig k;
  k.steady_ned = {c.current_ned[0], c.current_ned[1], c.current_ned[2]};
  k.gust_sigma_m_s = c.gust_sigma_m_s;
  k.gust_time_s = c.gust_time_s;
  k.gust_clip_m_s = c.gust_clip_m_s;
  // Its own stream, so that the gusts do not change when a sensor is added.
  k.seed = c.seed ^ 0x9e3779b97f4a7c15ULL;
  return k;
}

}  // namespace

sim::SimConfig SimBackend::validated(const sim::SimConfig& config) {
  config.validate();
  return config;
}

SimBackend::SimBackend(const sim::SimConfig& config, const core::Clock& clock,
                       const allocation::ThrusterLayout& layout)
    : config_(validated(config)),
      clock_(clock),
      physics_(sim::HydroParams::preset(config_.hydro_preset), layout, environment_from(config_)),
      thrusters_(layout, thruster_config_from(config_)),
      current_(current_config_from(config_)),
      sensors_(sensor_config_from(config_)),
      thruster_count_(layout.size()),
      step_ns_(config_.step_ns()),
      step_s_(static_cast<double>(config_.step_ns()) * 1e-9),
      command_(allocation::ThrustVector::Zero(layout.size())),
      effects_(config_.seed) {
  sim::BodyState s;
  s.position_ned = {0, 0, config_.initial_depth_m};
  const auto q = core::quaternion_from_euler_zyx(0, 0, config_.initial_heading_rad);
  s.attitude = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  physics_.reset(s);
  physics_.set_current_ned(current_.current_ned());
}

BackendCapabilities SimBackend::capabilities() const {
  return {
      .per_thruster_outputs = true,
      .has_position = sensors_.config().dvl || sensors_.config().usbl || sensors_.config().visual,
      .thruster_count = thruster_count_,
      // No arm, lights or servos are simulated yet: none, and the state says 0 of each.
      .manipulator_count = 0,
      .light_count = 0,
      .servo_count = 0};
}

std::error_code SimBackend::configure() {
  if (lifecycle_ == Lifecycle::finalized) {
    return std::make_error_code(std::errc::operation_not_permitted);
  }
  if (lifecycle_ == Lifecycle::active)
    return std::make_error_code(std::errc::device_or_resource_busy);
  lifecycle_ = Lifecycle::inactive;
  return {};
}

std::error_code SimBackend::activate() {
  if (lifecycle_ == Lifecycle::active) return {};
  if (lifecycle_ != Lifecycle::inactive) {
    return std::make_error_code(std::errc::operation_not_permitted);
  }
  lifecycle_ = Lifecycle::active;
  return {};
}

std::error_code SimBackend::deactivate() {
  go_neutral();
  if (lifecycle_ == Lifecycle::active) lifecycle_ = Lifecycle::inactive;
  return {};
}

void SimBackend::shutdown() {
  go_neutral();
  lifecycle_ = Lifecycle::finalized;
}

std::error_code SimBackend::write(const core::ActuatorCommand& cmd) {
  if (cmd.neutral) {
    go_neutral();
    return {};
  }
  if (lifecycle_ != Lifecycle::active) {
    go_neutral();
    return std::make_error_code(std::errc::operation_not_permitted);
  }
  if (cmd.thruster_count != thruster_count_) {
    go_neutral();
    return std::make_error_code(std::errc::invalid_argument);
  }
  for (int i = 0; i < thruster_count_; ++i) command_[i] = cmd.thrust_n[static_cast<std::size_t>(i)];
  return thrusters_.set_commands(command_);
}

std::error_code SimBackend::set_current_ned(const Eigen::Vector3d& current) {
  if (!current.allFinite() || current.cwiseAbs().maxCoeff() > 3) {
    return std::make_error_code(std::errc::invalid_argument);
  }
  current_.set_steady_ned(current);
  physics_.set_current_ned(current_.current_ned());
  return {};
}

std::error_code SimBackend::set_gusts(double sigma_m_s, double time_s, double clip_m_s) {
  try {
    current_.set_gusts(sigma_m_s, time_s, clip_m_s);
  } catch (const std::invalid_argument&) {
    return std::make_error_code(std::errc::invalid_argument);
  }
  return {};
}

core::VehicleState SimBackend::read(std::int64_t now_mono_ns) {
  if (!started_) {
    started_ = true;
    physics_t_ns_ = now_mono_ns;
  }
  // Whole steps only: the state lags now by less than one step, and the remainder is
  // carried to the next read, so the physics never depends on how often we are read.
  while (physics_t_ns_ + step_ns_ <= now_mono_ns) {
    // The current changes on the physics step; its NED acceleration is left out of the
    // hull's equations (RigidBodySim takes the current as steady within a step).
    current_.step(step_s_);
    physics_.set_current_ned(current_.current_ned());
    thrusters_.step(step_s_);
    physics_.set_thrusts(thrusters_.delivered());
    physics_.step(step_s_);
    physics_t_ns_ += step_ns_;
  }

  publish_pose(now_mono_ns);
  core::VehicleState s;
  s.t_mono_ns = now_mono_ns;
  s.t_utc_us = clock_.now_utc_us() - (clock_.now_mono_ns() - now_mono_ns) / 1000;
  sensors_.sample(now_mono_ns, physics_.state(), s);
  if (seabed_camera_ && sensors_.config().visual) {
    seabed_camera_->sample(now_mono_ns, physics_.state(), s);
  }
  effects_.apply(faults_, now_mono_ns, s);
  s.bus_voltage_v = thrusters_.bus_voltage_v();
  s.bus_current_a = thrusters_.bus_current_a();
  s.thruster_count = thruster_count_;
  for (int i = 0; i < thruster_count_; ++i) {
    s.thrust_n[static_cast<std::size_t>(i)] = thrusters_.delivered()[i];
  }
  return s;
}

std::error_code SimBackend::set_fault(sim::faults::FaultKind kind,
                                      const std::array<double, 2>& params,
                                      std::int64_t now_mono_ns) {
  using K = sim::faults::FaultKind;
  if (sim::faults::fault_info(kind).scope != sim::faults::FaultScope::kVehicle) {
    return std::make_error_code(std::errc::invalid_argument);
  }
  const bool thruster_fault = kind == K::kThrusterFailure || kind == K::kThrusterReduced;
  if (thruster_fault && (params[0] < 0 || params[0] >= thruster_count_)) {
    return std::make_error_code(std::errc::invalid_argument);
  }
  if (!faults_.set(kind, params, now_mono_ns).empty()) {
    return std::make_error_code(std::errc::invalid_argument);
  }
  apply_actuator_faults();
  return {};
}

std::error_code SimBackend::clear_fault(sim::faults::FaultKind kind) {
  if (sim::faults::fault_info(kind).scope != sim::faults::FaultScope::kVehicle) {
    return std::make_error_code(std::errc::invalid_argument);
  }
  faults_.clear(kind);
  apply_actuator_faults();
  return {};
}

void SimBackend::apply_actuator_faults() {
  using K = sim::faults::FaultKind;
  // Undo what the faults did before, then apply what is in force now.
  if (failed_by_fault_ >= 0) thrusters_.set_failed(failed_by_fault_, false);
  if (reduced_by_fault_ >= 0) thrusters_.set_efficiency(reduced_by_fault_, 1.0);
  failed_by_fault_ = reduced_by_fault_ = -1;
  if (faults_.active(K::kThrusterFailure)) {
    failed_by_fault_ = static_cast<int>(faults_.param(K::kThrusterFailure, 0));
    thrusters_.set_failed(failed_by_fault_, true);
  }
  if (faults_.active(K::kThrusterReduced)) {
    reduced_by_fault_ = static_cast<int>(faults_.param(K::kThrusterReduced, 0));
    thrusters_.set_efficiency(reduced_by_fault_, faults_.param(K::kThrusterReduced, 1));
  }
  thrusters_.set_supply_sag_v(faults_.active(K::kVoltageSag) ? faults_.param(K::kVoltageSag, 0)
                                                             : 0.0);
  thrusters_.set_extra_load_a(faults_.active(K::kOverCurrent) ? faults_.param(K::kOverCurrent, 0)
                                                              : 0.0);
}

void SimBackend::publish_pose(std::int64_t now_mono_ns) {
  const sim::BodyState& b = physics_.state();
  sim::TruthPose p;
  p.t_mono_ns = now_mono_ns;
  const Eigen::Vector3d v_ned = b.attitude.toRotationMatrix() * b.nu.head<3>();
  for (int k = 0; k < 3; ++k) {
    p.position_ned[static_cast<std::size_t>(k)] = b.position_ned[k];
    p.velocity_ned[static_cast<std::size_t>(k)] = v_ned[k];
  }
  p.attitude_wxyz = {b.attitude.w(), b.attitude.x(), b.attitude.y(), b.attitude.z()};
  pose_.publish(p);
}

}  // namespace scorpion::vehicle::backend
