#include "vehicle/control/ControlLoop.hpp"

#include "vehicle/core/Euler.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace scorpion::vehicle::control {

ControlLoop::ControlLoop(const ControlLoopConfig& cfg, core::Clock& clock,
                         backend::VehicleBackend& backend, AllocationStage& allocation)
    : cfg_(cfg),
      clock_(clock),
      backend_(backend),
      allocator_(allocation),
      mapping_(cfg.mapping),
      modes_(cfg.gains),
      watchdog_(cfg.input_timeout_s, cfg.failsafe_disarm_s),
      nav_(cfg.nav),
      supervisor_(cfg.alerts),
      mode_(cfg.initial_mode),
      gain_(cfg.initial_gain),
      timing_(static_cast<int>(cfg.rate_hz), static_cast<std::int64_t>(1e9 / cfg.rate_hz)),
      nominal_capacity_(allocation.axis_capacity()),
      output_(backend.capabilities()) {}

ControlLoop::~ControlLoop() {
  stop();
}

void ControlLoop::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
  if (cfg_.realtime_priority > 0) {
    sched_param p{};
    p.sched_priority = cfg_.realtime_priority;
    if (const int err = pthread_setschedparam(thread_.native_handle(), SCHED_FIFO, &p); err != 0) {
      realtime_ = false;
      std::fprintf(stderr,
                   "scorpiond: the control loop runs without real-time priority (SCHED_FIFO %d "
                   "refused: %s); its period may jitter under video load. Run as root, grant "
                   "CAP_SYS_NICE (setcap cap_sys_nice+ep scorpiond) or set "
                   "control.realtime_priority to 0 to silence this.\n",
                   cfg_.realtime_priority, std::strerror(err));
    } else {
      realtime_ = true;
    }
  }
}

void ControlLoop::stop() {
  if (running_.exchange(false) && thread_.joinable()) thread_.join();
  // Whatever the sticks said last, the final write is neutral.
  core::ActuatorCommand neutral;
  output_.neutral(clock_.now_mono_ns(), output_.capabilities().thruster_count, neutral);
  backend_.write(neutral);
}

void ControlLoop::run() {
  const auto period_ns = static_cast<std::int64_t>(1e9 / cfg_.rate_hz);
  std::int64_t next = clock_.now_mono_ns();
  while (running_.load(std::memory_order_relaxed)) {
    step();
    next += period_ns;
    const std::int64_t now = clock_.now_mono_ns();
    // After an overrun, start counting again from now rather than bursting to catch up.
    if (next < now) next = now;
    clock_.sleep_until_mono_ns(next);
  }
}

void ControlLoop::emit(ControlEvent::Kind kind, std::uint64_t id, bool ok,
                       safety::AlertSeverity sev, std::string_view code, std::string_view message) {
  ControlEvent e;
  e.kind = kind;
  e.t_mono_ns = clock_.now_mono_ns();
  e.t_utc_us = clock_.now_utc_us();
  e.command_id = id;
  e.ok = ok;
  e.severity = sev;
  e.set_code(code);
  e.set_message(message);
  e.armed = armed_;
  e.mode = mode_;
  e.input_stale = stale_;
  events_.push(e);
}

void ControlLoop::go_neutral_and_clear() {
  modes_.clear();  // zeroes incremental thrust too
  transfer_.cancel();
  input_ = PilotInput{};
}

void ControlLoop::forget_pilot_input(std::int64_t now) {
  go_neutral_and_clear();
  watchdog_.forget();
  // Stale from this instant: no snapshot of the previous pilot may drive the vehicle.
  watchdog_.restart(now - static_cast<std::int64_t>(cfg_.input_timeout_s * 1e9) - 1);
}

void ControlLoop::arm(std::uint64_t id, std::int64_t now) {
  using K = ControlEvent::Kind;
  if (armed_) {
    emit(K::kCommandResult, id, true, safety::AlertSeverity::kInfo, "ok", "already armed");
    return;
  }
  if (!watchdog_.stale(now) && mapping_.any_stick_deflected(input_)) {
    emit(K::kCommandResult, id, false, safety::AlertSeverity::kWarning, "arm_refused",
         "arming refused: a stick is outside its dead zone; centre the sticks and try again");
    return;
  }
  if (!have_state_) {
    emit(K::kCommandResult, id, false, safety::AlertSeverity::kWarning, "arm_refused",
         "arming refused: no measurement from the vehicle yet; wait for telemetry");
    return;
  }
  if (const auto ec = backend_.activate()) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "arming refused: backend '%s' did not activate (%s)",
                  backend_.name().c_str(), ec.message().c_str());
    emit(K::kCommandResult, id, false, safety::AlertSeverity::kWarning, "arm_refused", msg);
    return;
  }
  armed_ = true;
  modes_.capture(last_state_, nav_.estimate(), mode_);
  if (watchdog_.stale(now)) input_ = PilotInput{};  // no live input: start from centred sticks
  emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "armed", "armed");
  emit(K::kCommandResult, id, true, safety::AlertSeverity::kInfo, "ok", "armed");
}

void ControlLoop::disarm(std::uint64_t id, std::string_view why) {
  using K = ControlEvent::Kind;
  const bool was = armed_;
  armed_ = false;
  backend_.deactivate();
  modes_.clear();  // zeroes incremental thrust too
  transfer_.cancel();
  if (was) emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "disarmed", why);
  if (id != 0) emit(K::kCommandResult, id, true, safety::AlertSeverity::kInfo, "ok", why);
}

void ControlLoop::set_mode(ControlMode m, std::uint64_t id) {
  using K = ControlEvent::Kind;
  if (m == ControlMode::kStationKeep && m != mode_ && !nav_.estimate().position_valid) {
    emit(K::kCommandResult, id, false, safety::AlertSeverity::kWarning, "no_position",
         have_state_ && last_state_.visual_low_texture
             ? "station keeping refused: the seabed under the vehicle shows too little texture "
               "for visual station keeping; use depth_hold, or move over a textured bottom"
             : "station keeping refused: no valid position estimate (no DVL/USBL/camera fitted, "
               "or it stopped reporting); use depth_hold, or check the position sensors");
    return;
  }
  if (m != mode_) {
    mode_ = m;
    // Holds start from where the vehicle is, so the switch does not kick. A mode change lets go
    // of any held incremental thrust; entering incremental thrust holds the last demand.
    if (have_state_) modes_.capture(last_state_, nav_.estimate(), mode_);
    modes_.zero_incremental();
    if (m == ControlMode::kIncrementalThrust && last_cycle_drove_) {
      modes_.hold_incremental(last_demand_);
    }
    mode_switched_ = true;
    emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "mode", to_string(m));
  }
  emit(K::kCommandResult, id, true, safety::AlertSeverity::kInfo, "ok", to_string(m));
}

void ControlLoop::apply_input(const PilotInput& in) {
  // Sequence numbers must rise: a late or replayed snapshot is dropped.
  if (in.seq <= input_.seq) return;
  ButtonActions actions{};
  const int n = mapping_.pressed_actions(input_, in, actions);
  const bool was_stale = watchdog_.stale(in.t_rx_mono_ns);
  input_ = in;
  watchdog_.fed(in.t_rx_mono_ns);
  if (was_stale && armed_ && have_state_) modes_.capture(last_state_, nav_.estimate(), mode_);
  for (int i = 0; i < n; ++i) {
    switch (actions[static_cast<std::size_t>(i)]) {
      case ButtonAction::kArm:
        arm(0, in.t_rx_mono_ns);
        break;
      case ButtonAction::kDisarm:
        disarm(0, "disarmed by the pilot's button");
        break;
      case ButtonAction::kManual:
        set_mode(ControlMode::kManual, 0);
        break;
      case ButtonAction::kStabilize:
        set_mode(ControlMode::kStabilize, 0);
        break;
      case ButtonAction::kDepthHold:
        set_mode(ControlMode::kDepthHold, 0);
        break;
      case ButtonAction::kGainUp:
        gain_ = std::min(1.0, gain_ + 0.25);
        break;
      case ButtonAction::kGainDown:
        gain_ = std::max(0.25, gain_ - 0.25);
        break;
      case ButtonAction::kZeroThrust:
        zero_held_thrust();
        break;
      case ButtonAction::kConstantThrust:
        set_mode(ControlMode::kConstantThrust, 0);
        break;
      case ButtonAction::kIncrementalThrust:
        set_mode(ControlMode::kIncrementalThrust, 0);
        break;
      case ButtonAction::kStationKeep:
        set_mode(ControlMode::kStationKeep, 0);  // refused with an event without a position
        break;
      case ButtonAction::kNone:
        break;
    }
  }
}

void ControlLoop::apply(const ControlCommand& cmd, std::int64_t now) {
  using K = ControlEvent::Kind;
  switch (cmd.kind) {
    case ControlCommand::Kind::kInput:
      apply_input(cmd.input);
      break;
    case ControlCommand::Kind::kArm:
      arm(cmd.id, now);
      break;
    case ControlCommand::Kind::kDisarm:
      disarm(cmd.id, "disarmed");
      break;
    case ControlCommand::Kind::kSetMode:
      set_mode(cmd.mode, cmd.id);
      break;
    case ControlCommand::Kind::kPilotChanged:
      // A new pilot starts its own sequence numbers and must send input before it drives.
      forget_pilot_input(now);
      if (cmd.id != 0)
        emit(K::kCommandResult, cmd.id, true, safety::AlertSeverity::kInfo, "ok", "pilot changed");
      break;
    case ControlCommand::Kind::kPilotLost:
      forget_pilot_input(now);
      if (armed_) {
        emit(K::kAlert, 0, true, safety::AlertSeverity::kCritical, "pilot_lost",
             "pilot link lost: thrusters neutral, holds cleared; the vehicle disarms if no pilot "
             "returns");
      }
      break;
    case ControlCommand::Kind::kSetThrusterEnabled:
      set_thruster_enabled(cmd.thruster, cmd.enabled, cmd.id);
      break;
    case ControlCommand::Kind::kSetTuning:
      set_tuning(cmd.tuning, cmd.id);
      break;
    case ControlCommand::Kind::kSetFault:
    case ControlCommand::Kind::kClearFault:
      set_fault(cmd, now);
      break;
    case ControlCommand::Kind::kStartSweep:
      start_sweep(cmd);
      break;
    case ControlCommand::Kind::kAbortSweep:
      if (!sweep_.running()) {
        emit(K::kCommandResult, cmd.id, false, safety::AlertSeverity::kInfo, "no_sweep",
             "no yaw sweep is running");
        break;
      }
      abort_sweep("pilot_abort", "yaw sweep aborted by the pilot");
      emit(K::kCommandResult, cmd.id, true, safety::AlertSeverity::kInfo, "ok", "sweep aborted");
      break;
  }
}

void ControlLoop::start_sweep(const ControlCommand& cmd) {
  using K = ControlEvent::Kind;
  if (!armed_ || !have_state_) {
    emit(K::kCommandResult, cmd.id, false, safety::AlertSeverity::kInfo, "not_armed",
         "the yaw sweep needs the vehicle armed: arm first");
    return;
  }
  if (sweep_.running()) {
    emit(K::kCommandResult, cmd.id, false, safety::AlertSeverity::kInfo, "sweep_running",
         "a yaw sweep is already running: abort it first");
    return;
  }
  // Station keeping holds the position while the vehicle turns.
  if (mode_ != ControlMode::kStationKeep) set_mode(ControlMode::kStationKeep, 0);
  if (mode_ != ControlMode::kStationKeep) {
    emit(K::kCommandResult, cmd.id, false, safety::AlertSeverity::kWarning, "no_position",
         "the yaw sweep needs station keeping, which needs a valid position estimate (DVL or "
         "USBL)");
    return;
  }
  const double heading = core::euler_zyx_from_quaternion(last_state_.attitude_wxyz)[2];
  if (!sweep_.start(cmd.sweep, heading)) {
    emit(K::kCommandResult, cmd.id, false, safety::AlertSeverity::kInfo, "bad_sweep",
         "sweep rate must be 0.5-30 deg/s and its step 1-90 deg");
    return;
  }
  ++sweep_id_;
  emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "sweep", "running");
  emit(K::kCommandResult, cmd.id, true, safety::AlertSeverity::kInfo, "ok", "sweep started");
}

void ControlLoop::abort_sweep(std::string_view reason, std::string_view message) {
  if (!sweep_.running()) return;
  sweep_.abort(reason);
  emit(ControlEvent::Kind::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "sweep",
       "aborted");
  emit(ControlEvent::Kind::kAlert, 0, true, safety::AlertSeverity::kInfo, "sweep_aborted", message);
}

void ControlLoop::run_sweep(const core::VehicleState& s, bool drive, double dt) {
  if (!sweep_.running()) return;
  if (!drive) {
    abort_sweep("not_driving", "yaw sweep aborted: disarmed or no live pilot input");
    return;
  }
  if (mode_ != ControlMode::kStationKeep) {
    abort_sweep("mode_changed", "yaw sweep aborted: the mode changed");
    return;
  }
  // The pilot's sticks always win: any deflection ends the sweep and drives this cycle.
  if (mapping_.any_stick_deflected(input_)) {
    abort_sweep("pilot_stick", "yaw sweep aborted: the pilot took the sticks");
    return;
  }
  const double heading = core::euler_zyx_from_quaternion(s.attitude_wxyz)[2];
  const double setpoint = sweep_.update(heading, dt);
  modes_.steer_heading(setpoint, sweep_.setpoint_rate());
  if (!sweep_.running()) {
    emit(ControlEvent::Kind::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "sweep", "done");
  }
}

void ControlLoop::set_thruster_enabled(int thruster, bool enabled, std::uint64_t id) {
  using K = ControlEvent::Kind;
  if (!allocator_.set_thruster_enabled(thruster, enabled)) {
    emit(K::kCommandResult, id, false, safety::AlertSeverity::kInfo, "bad_thruster",
         "no such thruster; outputs are numbered from 0 in layout order");
    return;
  }
  emit(K::kCommandResult, id, true, safety::AlertSeverity::kInfo, "ok",
       enabled ? "thruster enabled" : "thruster disabled");
  emit(K::kAlert, 0, true, enabled ? safety::AlertSeverity::kInfo : safety::AlertSeverity::kWarning,
       enabled ? "thruster_enabled" : "thruster_disabled",
       enabled ? "a thruster is back in the allocation"
               : "a thruster is out of the allocation: it outputs 0 and the others re-plan; "
                 "the axis capacities shrink");
  emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "thrusters", "changed");
}

void ControlLoop::set_fault(const ControlCommand& cmd, std::int64_t now) {
  using K = ControlEvent::Kind;
  const bool set = cmd.kind == ControlCommand::Kind::kSetFault;
  const std::error_code ec =
      set ? backend_.set_fault(cmd.fault, cmd.fault_params, now) : backend_.clear_fault(cmd.fault);
  if (ec == std::errc::operation_not_supported) {
    emit(K::kCommandResult, cmd.id, false, safety::AlertSeverity::kInfo, "faults_unsupported",
         "faults are injected only into the simulator (server.backend sim); this backend is a "
         "real vehicle");
    return;
  }
  if (ec) {
    emit(K::kCommandResult, cmd.id, false, safety::AlertSeverity::kInfo, "bad_fault",
         "the simulator refused the fault: its parameters are out of range or it names a "
         "thruster the layout lacks (GET /api/v1/sim/faults lists them)");
    return;
  }
  // Whoever reads the snapshot after this answer must see the fault: publish it now rather
  // than at the end of the cycle.
  if (const sim::faults::FaultSet* f = backend_.faults(); f != nullptr) {
    snap_.faults = *f;
    snapshot_.publish(snap_);
  }
  emit(K::kCommandResult, cmd.id, true, safety::AlertSeverity::kInfo, "ok",
       set ? "fault injected" : "fault cleared");
  emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "faults",
       set ? "injected" : "cleared");
}

void ControlLoop::supervise(std::int64_t now) {
  safety::SupervisorInput in;
  in.state = &snap_.state;
  in.armed = armed_;
  in.thrust_feedback = output_.per_thruster() && snap_.state.thruster_count > 0;
  in.thruster_count = snap_.thruster_count;
  in.thrust_cmd_n = &snap_.thrust_cmd_n;
  double sum = 0;
  for (int i = 0; i < snap_.thruster_count && i < core::kMaxThrusters; ++i) {
    sum += snap_.current_a[static_cast<std::size_t>(i)];
  }
  in.thrusters_current_a = sum;
  for (const safety::AlertChange& c : supervisor_.update(in, now)) {
    ControlEvent e;
    e.kind = ControlEvent::Kind::kAlert;
    e.t_mono_ns = now;
    e.t_utc_us = clock_.now_utc_us();
    e.severity = c.severity;
    e.set_code(c.code_str());
    e.set_message(c.message_str());
    e.condition = true;
    e.alert_active = c.active;
    e.armed = armed_;
    e.mode = mode_;
    e.input_stale = stale_;
    events_.push(e);
    respond(c);
  }
}

void ControlLoop::respond(const safety::AlertChange& c) {
  using K = ControlEvent::Kind;
  if (!c.active || !armed_) return;
  if (cfg_.surface_on_leak && c.code_str() == "leak") {
    if (mode_ != ControlMode::kDepthHold) set_mode(ControlMode::kDepthHold, 0);
    modes_.set_depth_setpoint(0.0);
    emit(K::kAlert, 0, true, safety::AlertSeverity::kCritical, "auto_surface",
         "automatic response to the leak: depth hold with the setpoint at the surface; the "
         "pilot can still steer and can take over with another mode");
  } else if (cfg_.hold_on_dvl_loss && c.code_str() == "dvl_lost" &&
             (mode_ == ControlMode::kManual || mode_ == ControlMode::kStabilize)) {
    set_mode(ControlMode::kDepthHold, 0);
    emit(K::kAlert, 0, true, safety::AlertSeverity::kWarning, "auto_depth_hold",
         "automatic response to the DVL loss: depth hold, so the vehicle keeps its depth while "
         "the pilot flies by hand");
  }
}

void ControlLoop::zero_held_thrust() {
  // Only the incremental hold: the pilot's "all stop" for that mode, a no-op in the others.
  modes_.zero_incremental();
  transfer_.cancel();
}

void ControlLoop::set_tuning(const ControlTuning& t, std::uint64_t id) {
  // Between two cycles, on the loop's own thread: no lock, no allocation. The PIDs keep their
  // integrators (kept in output units), so new gains do not kick.
  mapping_ = InputMapping(t.mapping);
  modes_.set_gains(t.gains);
  watchdog_.set_timeouts(t.input_timeout_s, t.failsafe_disarm_s);
  allocator_.set_slew_n_per_s(t.slew_n_per_s);
  allocator_.set_current_budget_a(t.current_budget_a);
  emit(ControlEvent::Kind::kCommandResult, id, true, safety::AlertSeverity::kInfo, "ok",
       "parameters applied");
}

void ControlLoop::navigate(core::VehicleState& s) {
  const Eigen::Quaterniond q(s.attitude_wxyz[0], s.attitude_wxyz[1], s.attitude_wxyz[2],
                             s.attitude_wxyz[3]);
  // The force planned last cycle (zero while neutral) drives the velocity predictor.
  const Eigen::Vector3d f_ned = q * result_.achieved.head<3>();
  const nav::NavEstimate& e = nav_.update(s, {f_ned.x(), f_ned.y()});
  s.position_ned = e.position_ned;
  s.position_valid = e.position_valid;
  s.velocity_valid = e.velocity_valid;
  const Eigen::Vector3d v_body =
      q.conjugate() * Eigen::Vector3d(e.velocity_ned[0], e.velocity_ned[1], e.velocity_ned[2]);
  for (int k = 0; k < 3; ++k) s.velocity_body[static_cast<std::size_t>(k)] = v_body[k];
}

void ControlLoop::check_position_source() {
  using K = ControlEvent::Kind;
  if (mode_ != ControlMode::kStationKeep || nav_.estimate().position_valid) return;
  mode_ = ControlMode::kDepthHold;
  modes_.capture(last_state_, nav_.estimate(), mode_);
  mode_switched_ = true;  // blended like any other switch
  if (last_state_.visual_low_texture) {
    emit(K::kAlert, 0, true, safety::AlertSeverity::kWarning, "position_lost",
         "the seabed under the vehicle shows too little texture for visual station keeping: now "
         "in depth hold, drifting with the current; take over or move over a textured bottom");
  } else {
    emit(K::kAlert, 0, true, safety::AlertSeverity::kWarning, "position_lost",
         "station keeping lost its position source (DVL/USBL/camera silent): now in depth hold; "
         "the vehicle drifts with the current, take over or check the position sensors");
  }
  emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "mode", to_string(mode_));
}

void ControlLoop::step() {
  using K = ControlEvent::Kind;
  const std::int64_t now = clock_.now_mono_ns();
  const double dt = last_step_ns_ == 0
                        ? 1.0 / cfg_.rate_hz
                        : std::clamp(static_cast<double>(now - last_step_ns_) * 1e-9, 0.0, 0.05);
  if (last_step_ns_ != 0 && timing_.add(now - last_step_ns_)) {
    const LoopTiming::Summary& t = timing_.last();
    snap_.loop_p50_us = t.p50_us;
    snap_.loop_p99_us = t.p99_us;
    snap_.loop_max_us = t.max_us;
    snap_.loop_overruns = t.overruns;
    snap_.loop_windows = timing_.windows();
  }
  last_step_ns_ = now;
  ++cycle_;

  commands_.try_drain([&](const ControlCommand& c) { apply(c, now); });
  allocator_.refresh_envelope();

  core::VehicleState s = backend_.read(now);
  navigate(s);
  last_state_ = s;
  have_state_ = true;
  check_position_source();

  const bool stale = watchdog_.stale(now);
  if (stale != stale_) {
    stale_ = stale;
    if (armed_ && stale) {
      go_neutral_and_clear();
      emit(K::kAlert, 0, true, safety::AlertSeverity::kCritical, "input_stale",
           "no valid pilot input for more than the input timeout: thrusters neutral, holds "
           "cleared");
    }
    emit(K::kStateChanged, 0, true, safety::AlertSeverity::kInfo, "input",
         stale ? "stale" : "live");
  }
  if (armed_ && stale && watchdog_.disarm_due(now)) {
    disarm(0, "disarmed by the pilot-input failsafe");
    emit(K::kAlert, 0, true, safety::AlertSeverity::kWarning, "failsafe_disarm",
         "disarmed: pilot input stale for longer than the failsafe time");
  }

  allocation::Wrench demand = allocation::Wrench::Zero();
  const allocation::Wrench& cap = allocator_.axis_capacity();
  core::ActuatorCommand& cmd = command_;
  output_.neutral(now, s.thruster_count, cmd);
  const bool drive = armed_ && !stale;
  run_sweep(s, drive, dt);
  if (drive) {
    demand = modes_.compute(mode_, mapping_.demand(input_), gain_, cap, allocator_.envelope(), s,
                            nav_.estimate(), dt);
    if (mode_switched_ && last_cycle_drove_) {
      transfer_.start(last_demand_, demand, modes_.gains().mode_blend_s);
    }
    demand = transfer_.apply(demand, dt);
    if (output_.per_thruster()) {
      allocator_.solve(demand, dt, result_);
      output_.thrusters(now, allocator_.last(), cmd);
    } else {
      // The autopilot allocates: what it is asked for within the capacities is what it gives.
      result_.achieved = output_.effort(now, demand, cap, s.thruster_count, cmd);
    }
    // The controllers are owed only their own part of what was achieved, not the blend's.
    modes_.back_calculate(result_.achieved - transfer_.offset(), dt);
  } else {
    allocator_.neutral();
    transfer_.cancel();
    result_.achieved.setZero();
    result_.thrust_n.setZero();
  }
  mode_switched_ = false;
  last_cycle_drove_ = drive;
  last_demand_ = demand;
  cmd.pilot_live = !stale;  // an autopilot backend stops its GCS heartbeat without a pilot
  if (const auto ec = backend_.write(cmd); ec && armed_) {
    disarm(0, "disarmed: the backend refused a write");
    emit(K::kAlert, 0, true, safety::AlertSeverity::kCritical, "backend_write",
         "the vehicle backend refused the thruster command; disarmed, check the backend");
  }

  snap_.cycle = cycle_;
  snap_.state = s;
  snap_.armed = armed_;
  snap_.mode = mode_;
  snap_.input_stale = stale_;
  snap_.input_age_s = watchdog_.has_input() ? watchdog_.age_s(now) : -1.0;
  snap_.input_seq = input_.seq;
  snap_.gain = gain_;
  for (int k = 0; k < 6; ++k) {
    snap_.wrench_demand[static_cast<std::size_t>(k)] = demand[k];
    snap_.wrench_achieved[static_cast<std::size_t>(k)] = result_.achieved[k];
    snap_.axis_capacity[static_cast<std::size_t>(k)] = cap[k];
  }
  snap_.thruster_count = cmd.thruster_count;
  for (int i = 0; i < cmd.thruster_count && i < core::kMaxThrusters; ++i) {
    snap_.thrust_cmd_n[static_cast<std::size_t>(i)] =
        cmd.neutral ? 0.0 : cmd.thrust_n[static_cast<std::size_t>(i)];
    snap_.thrust_max_n[static_cast<std::size_t>(i)] = allocator_.upper_limit(i);
    snap_.thruster_enabled[static_cast<std::size_t>(i)] = allocator_.thruster_enabled(i);
  }
  const auto& alloc = allocator_.last();
  for (int i = 0; i < cmd.thruster_count && i < core::kMaxThrusters; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool live = !cmd.neutral && output_.per_thruster() && i < alloc.thruster_count;
    snap_.pwm_us[k] = live ? cmd.pwm_us[k] : 1500.0;  // the ESCs' neutral pulse
    snap_.current_a[k] = live ? alloc.current_a[i] : 0.0;
    // At a thrust limit, not merely at the edge of this cycle's slew window (which the
    // allocator's own flag also counts): that is what the pilot needs to see.
    const double c = snap_.thrust_cmd_n[k];
    const double limit = c >= 0 ? allocator_.upper_limit(i) : allocator_.lower_limit(i);
    snap_.saturated[k] = live && alloc.saturated[k] && std::abs(c) >= 0.98 * std::abs(limit);
  }
  const auto& held = modes_.incremental_held();
  for (int k = 0; k < 6; ++k) {
    snap_.axis_capacity_nominal[static_cast<std::size_t>(k)] = nominal_capacity_[k];
    snap_.incremental_held[static_cast<std::size_t>(k)] = held[k];
  }
  snap_.blending = transfer_.active();
  const auto& sp = modes_.setpoints();
  snap_.depth_held = sp.depth_held;
  snap_.depth_setpoint_m = sp.depth_m;
  snap_.heading_held = sp.heading_held;
  snap_.heading_setpoint_rad = sp.heading_rad;
  snap_.position_held = sp.position_held && mode_ == ControlMode::kStationKeep;
  snap_.north_setpoint_m = sp.north_m;
  snap_.east_setpoint_m = sp.east_m;
  snap_.weathervane = sp.weathervane;
  snap_.sweep_state = static_cast<std::uint8_t>(sweep_.state());
  snap_.sweep_turned_rad = sweep_.turned_rad();
  snap_.sweep_progress = sweep_.progress();
  snap_.sweep_frames_due = sweep_.frames_due();
  snap_.sweep_frame_count = sweep_.frame_count();
  snap_.sweep_id = sweep_id_;
  {
    const auto reason = sweep_.reason();
    snap_.sweep_reason.fill('\0');
    std::copy_n(reason.begin(), std::min(reason.size(), snap_.sweep_reason.size() - 1),
                snap_.sweep_reason.begin());
  }
  snap_.nav_sigma_m = nav_.estimate().horizontal_sigma_m;
  snap_.loop_period_s = dt;
  const sim::faults::FaultSet* faults = backend_.faults();
  snap_.faults_supported = faults != nullptr;
  snap_.faults = faults != nullptr ? *faults : sim::faults::FaultSet{};
  supervise(now);
  snapshot_.publish(snap_);
}

}  // namespace scorpion::vehicle::control
