#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <system_error>

#include <Eigen/Core>

#include "vehicle/allocation/ThrusterLayout.hpp"
#include "vehicle/backend/VehicleBackend.hpp"
#include "vehicle/core/Clock.hpp"
#include "vehicle/core/LatestValue.hpp"
#include "vehicle/sim/CurrentModel.hpp"
#include "vehicle/sim/RigidBodySim.hpp"
#include "vehicle/sim/SeabedCameraSensor.hpp"
#include "vehicle/sim/SensorModel.hpp"
#include "vehicle/sim/SimConfig.hpp"
#include "vehicle/sim/ThrusterModel.hpp"
#include "vehicle/sim/TruthPose.hpp"
#include "vehicle/sim/faults/FaultEffects.hpp"
#include "vehicle/sim/faults/FaultSet.hpp"

namespace scorpion::vehicle::backend {

// The built-in simulator as a backend: 6-DoF physics, T200 thruster model, water current with
// gusts (advanced on the physics step), simulated sensors of a named profile.
// read(now) advances the physics in fixed steps (SimConfig::step_s) up to now, so the
// physics does not depend on the control rate; the first read only sets the time origin.
//
// Thread-safety: none. read(), write(), the lifecycle calls and the set_* methods must all
// come from the control-loop thread; other threads (the server) pass requests through the
// control loop's command queue rather than calling in here.
class SimBackend final : public VehicleBackend {
 public:
  // Throws std::invalid_argument naming the field when the configuration is unusable. The
  // clock only supplies t_utc_us beside the t_mono_ns given to read().
  SimBackend(const sim::SimConfig& config, const core::Clock& clock,
             const allocation::ThrusterLayout& layout = allocation::vectored_6dof_layout());

  [[nodiscard]] std::string name() const override { return "sim"; }
  [[nodiscard]] BackendCapabilities capabilities() const override;

  std::error_code configure() override;
  std::error_code activate() override;
  std::error_code deactivate() override;
  void shutdown() override;
  [[nodiscard]] bool active() const override { return lifecycle_ == Lifecycle::active; }

  core::VehicleState read(std::int64_t now_mono_ns) override;
  // Per-thruster thrusts in N (layout order). Neutral is always accepted. Not active ->
  // std::errc::operation_not_permitted; wrong thruster_count or non-finite thrust ->
  // std::errc::invalid_argument; in both cases the outputs go neutral.
  std::error_code write(const core::ActuatorCommand& cmd) override;

  // The true state of the hull (for tests and the simulator's own views, never for control).
  [[nodiscard]] const sim::BodyState& truth() const { return physics_.state(); }
  [[nodiscard]] const sim::RigidBodySim& physics() const { return physics_; }
  [[nodiscard]] const sim::ThrusterModel& thrusters() const { return thrusters_; }
  // What the thrusters are being told now (the delivered thrust follows with its lag).
  [[nodiscard]] const allocation::ThrustVector& commanded_thrust() const {
    return thrusters_.commanded();
  }

  // Faults on demand (vehicle/sim/faults): sensors through FaultEffects, thrusters and the bus
  // through the thruster model. A thruster fault naming a thruster the layout lacks is
  // std::errc::invalid_argument.
  std::error_code set_fault(sim::faults::FaultKind kind, const std::array<double, 2>& params,
                            std::int64_t now_mono_ns) override;
  std::error_code clear_fault(sim::faults::FaultKind kind) override;
  [[nodiscard]] const sim::faults::FaultSet* faults() const override { return &faults_; }

  // Steady water current in NED, m/s; std::errc::invalid_argument unless finite and within
  // 3 m/s per component. The gusts carry on on top of it.
  std::error_code set_current_ned(const Eigen::Vector3d& current);
  // Gust statistics; std::errc::invalid_argument outside the CurrentConfig ranges.
  std::error_code set_gusts(double sigma_m_s, double time_s, double clip_m_s);
  [[nodiscard]] Eigen::Vector3d current_ned() const { return current_.current_ned(); }
  void set_leak(bool leak) { sensors_.set_leak(leak); }
  // The simulated hardware failing (not the pilot's disable, which is the allocator's): a
  // dead thruster delivers 0. False when i is not a thruster.
  bool set_thruster_failed(int i, bool failed) { return thrusters_.set_failed(i, failed); }
  // A position sensor dying or coming back (DVL bottom lock lost, USBL link down).
  void set_dvl_working(bool working) { sensors_.set_dvl_working(working); }
  void set_usbl_working(bool working) { sensors_.set_usbl_working(working); }
  void set_usbl_bias_ned(const Eigen::Vector3d& bias) { sensors_.set_usbl_bias_ned(bias); }
  [[nodiscard]] const sim::SensorModel& sensors() const { return sensors_; }
  // The down-looking camera of the visual profile (sim::camera::SeabedOdometer): sampled on
  // every read after the other sensors. Without one, the visual profile reports no position.
  void set_seabed_camera(std::unique_ptr<sim::SeabedCameraSensor> camera) {
    seabed_camera_ = std::move(camera);
  }
  [[nodiscard]] sim::SeabedCameraSensor* seabed_camera() const { return seabed_camera_.get(); }
  // The true pose after each read(), readable from any thread (the synthetic cameras).
  [[nodiscard]] const core::LatestValue<sim::TruthPose>& truth_pose() const { return pose_; }

 private:
  enum class Lifecycle { unconfigured, inactive, active, finalized };

  static sim::SimConfig validated(const sim::SimConfig& config);
  void go_neutral() { thrusters_.set_neutral(); }
  void publish_pose(std::int64_t now_mono_ns);
  // Puts the thruster model in line with the thruster and bus faults in force.
  void apply_actuator_faults();

  sim::SimConfig config_;
  const core::Clock& clock_;
  sim::RigidBodySim physics_;
  sim::ThrusterModel thrusters_;
  sim::CurrentModel current_;
  sim::SensorModel sensors_;
  int thruster_count_;
  std::int64_t step_ns_;
  double step_s_;
  Lifecycle lifecycle_ = Lifecycle::unconfigured;
  bool started_ = false;
  std::int64_t physics_t_ns_ = 0;
  allocation::ThrustVector command_;
  core::LatestValue<sim::TruthPose> pose_;
  sim::faults::FaultSet faults_;
  std::unique_ptr<sim::SeabedCameraSensor> seabed_camera_;
  sim::faults::FaultEffects effects_;
  // The thrusters the failure and reduced-thrust faults last touched (-1: none).
  int failed_by_fault_ = -1;
  int reduced_by_fault_ = -1;
};

}  // namespace scorpion::vehicle::backend
