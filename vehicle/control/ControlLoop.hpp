#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "vehicle/backend/VehicleBackend.hpp"
#include "vehicle/control/ActuatorOutput.hpp"
#include "vehicle/control/AllocationStage.hpp"
#include "vehicle/control/BumplessTransfer.hpp"
#include "vehicle/control/ControlCommand.hpp"
#include "vehicle/control/ControlEvent.hpp"
#include "vehicle/control/ControlLoopConfig.hpp"
#include "vehicle/control/ControlSnapshot.hpp"
#include "vehicle/control/LoopTiming.hpp"
#include "vehicle/control/YawSweep.hpp"
#include "vehicle/core/Clock.hpp"
#include "vehicle/core/CommandQueue.hpp"
#include "vehicle/core/EventRing.hpp"
#include "vehicle/core/LatestValue.hpp"
#include "vehicle/nav/NavEstimator.hpp"
#include "vehicle/safety/AlertSupervisor.hpp"
#include "vehicle/safety/InputWatchdog.hpp"

namespace scorpion::vehicle::control {

// The fixed-rate loop: commands -> backend read -> mode logic -> allocation -> safety ->
// backend write -> publish. The backend's capabilities, read once here, decide the output
// side (ActuatorOutput): per-thruster backends get allocated thrust and PWM; per-axis ones get
// the wrench as an effort and no allocation. It runs on its own thread (start/stop) or is stepped
// by a test with a ManualClock; it never blocks on I/O and never allocates in the steady state.
class ControlLoop {
 public:
  using Events = core::EventRing<ControlEvent, 512>;

  ControlLoop(const ControlLoopConfig& cfg, core::Clock& clock, backend::VehicleBackend& backend,
              AllocationStage& allocation);
  ~ControlLoop();
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  void start();
  // Stops the thread; the last thing written to the backend is neutral.
  void stop();
  // One cycle at the clock's current time.
  void step();

  // From any thread: false when the queue is full.
  bool submit(const ControlCommand& cmd) { return commands_.push(cmd); }
  [[nodiscard]] const core::LatestValue<ControlSnapshot>& snapshots() const { return snapshot_; }
  [[nodiscard]] const Events& events() const { return events_; }
  [[nodiscard]] const ControlLoopConfig& config() const { return cfg_; }
  // The loop's thread got its SCHED_FIFO priority (after start()).
  [[nodiscard]] bool realtime() const { return realtime_; }
  // The navigation estimate of the last step: for whoever steps the loop on its own thread
  // (the scenario runner); other threads read the snapshot.
  [[nodiscard]] const nav::NavEstimate& navigation() const { return nav_.estimate(); }

 private:
  void apply(const ControlCommand& cmd, std::int64_t now);
  void apply_input(const PilotInput& in);
  void arm(std::uint64_t id, std::int64_t now);
  void disarm(std::uint64_t id, std::string_view why);
  void set_mode(ControlMode m, std::uint64_t id);
  void set_thruster_enabled(int thruster, bool enabled, std::uint64_t id);
  void set_tuning(const ControlTuning& t, std::uint64_t id);
  void set_fault(const ControlCommand& cmd, std::int64_t now);
  void start_sweep(const ControlCommand& cmd);
  void abort_sweep(std::string_view reason, std::string_view message);
  // The yaw sweep's cycle: aborts when the pilot's sticks move, the mode changes or the loop
  // stops driving; otherwise steers the held heading.
  void run_sweep(const core::VehicleState& s, bool drive, double dt);
  // The health supervisor on this cycle's state: its changes become alerts, and the optional
  // automatic responses act on them.
  void supervise(std::int64_t now);
  void respond(const safety::AlertChange& c);
  void zero_held_thrust();
  void go_neutral_and_clear();
  void forget_pilot_input(std::int64_t now);
  void emit(ControlEvent::Kind kind, std::uint64_t id, bool ok, safety::AlertSeverity sev,
            std::string_view code, std::string_view message);
  void run();
  // Navigation: runs the estimator on this cycle's sensors and puts its position and
  // velocity into the state the modes see (the sensors never give position themselves).
  void navigate(core::VehicleState& s);
  // Station keeping without a valid position falls back to depth hold, with an alert.
  void check_position_source();

  ControlLoopConfig cfg_;
  core::Clock& clock_;
  backend::VehicleBackend& backend_;
  AllocationStage& allocator_;
  InputMapping mapping_;
  ModeController modes_;
  YawSweep sweep_;
  std::uint32_t sweep_id_ = 0;
  safety::InputWatchdog watchdog_;
  nav::NavEstimator nav_;
  safety::AlertSupervisor supervisor_;

  core::CommandQueue<ControlCommand, 64> commands_;
  core::LatestValue<ControlSnapshot> snapshot_;
  Events events_;

  // Loop state, touched only by the loop's thread (or the test that steps it).
  ControlSnapshot snap_{};
  PilotInput input_{};
  core::VehicleState last_state_{};
  bool have_state_ = false;
  bool armed_ = false;
  bool stale_ = true;
  ControlMode mode_;
  double gain_;
  std::int64_t last_step_ns_ = 0;
  std::uint64_t cycle_ = 0;
  LoopTiming timing_;  // the measured period, summarised each second
  AllocationStage::Output result_{};
  // Bumpless mode switches: the wrench of the last driving cycle, and the blend from it.
  allocation::Wrench last_demand_ = allocation::Wrench::Zero();
  bool last_cycle_drove_ = false;
  bool mode_switched_ = false;
  BumplessTransfer transfer_;
  allocation::Wrench nominal_capacity_ = allocation::Wrench::Zero();
  ActuatorOutput output_;
  core::ActuatorCommand command_{};  // this cycle's write, kept so a step copies no arrays

  std::atomic<bool> running_{false};
  bool realtime_ = false;
  std::thread thread_;
};

}  // namespace scorpion::vehicle::control
