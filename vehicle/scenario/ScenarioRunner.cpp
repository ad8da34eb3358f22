#include "vehicle/scenario/ScenarioRunner.hpp"

#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "vehicle/core/Euler.hpp"
#include "vehicle/core/ManualClock.hpp"
#include "vehicle/rig/VehicleRig.hpp"
#include "vehicle/sim/camera/SeabedOdometer.hpp"
#include "vehicle/sim/render/PreparedScene.hpp"

namespace scorpion::vehicle::scenario {

namespace {

constexpr double kDegPerRad = 180 / std::numbers::pi;

// The rig of one run: the scenario's sea and rate on scorpiond's wiring, but on a ManualClock
// and in stabilize at the start, with the default allocation (as scorpiond's defaults).
rig::RigConfig rig_config(const Scenario& sc, const control::ControlLoopConfig& control) {
  rig::RigConfig c;
  c.sim = sc.sim_config();
  c.control = control;
  c.control.rate_hz = sc.control_rate_hz;
  c.control.initial_mode = control::ControlMode::kStabilize;
  return c;
}

// The scene the down camera of the visual profile sees: the simulator's default one at the
// scenario's seabed depth (bare: featureless and empty). The seabed texture takes a second to
// make, so it is made once per process and shared.
std::shared_ptr<const sim::render::PreparedScene> seabed_scene(double depth_m, bool bare) {
  static std::mutex mu;
  static std::shared_ptr<const sim::render::PreparedScene> base;
  std::lock_guard lock(mu);
  if (!base) {
    base = std::make_shared<const sim::render::PreparedScene>(sim::render::Scene::default_scene());
  }
  sim::render::Scene s = base->scene();
  s.seabed_depth_m = depth_m;
  if (bare) {
    s.bare_seabed = true;
    s.objects.clear();
  }
  return base->with(std::move(s));
}

double true_yaw(const sim::BodyState& b) {
  const auto& q = b.attitude;
  return core::euler_zyx_from_quaternion({q.w(), q.x(), q.y(), q.z()})[2];
}

}  // namespace

ScenarioReport ScenarioRunner::run(std::vector<TraceRow>* trace) const {
  rig::VehicleRig vehicle(rig_config(sc_, control_),
                          std::make_unique<core::ManualClock>(1'000'000'000));
  try {
    vehicle.configure();
  } catch (const std::runtime_error& e) {
    throw ScenarioError("scenario '" + sc_.name + "': " + e.what());
  }
  core::ManualClock& clock = *vehicle.manual_clock();
  backend::SimBackend& sim = *vehicle.sim();
  sim::camera::SeabedOdometer* odometer = nullptr;
  if (sim.sensors().config().visual) {
    try {
      auto cam = std::make_unique<sim::camera::SeabedOdometer>(
          seabed_scene(sc_.seabed_depth_m, sc_.seabed == "bare"));
      odometer = cam.get();
      sim.set_seabed_camera(std::move(cam));
    } catch (const std::invalid_argument& e) {
      throw ScenarioError("scenario '" + sc_.name + "': the down camera's scene: " + e.what());
    }
  }
  control::ControlLoop& loop = vehicle.loop();
  ScenarioReport rep;
  rep.name = sc_.name;
  rep.seed = sc_.seed;
  rep.sensor_profile = sc_.sensor_profile;
  rep.duration_s = sc_.duration_s;
  rep.window_start_s = sc_.window_start_s;
  rep.window_end_s = sc_.window_end_s;

  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / sc_.control_rate_hz));
  const double dt = static_cast<double>(period_ns) * 1e-9;
  const auto cycles = static_cast<std::int64_t>(std::llround(sc_.duration_s / dt));
  const auto trace_every =
      std::max<std::int64_t>(1, std::llround(sc_.control_rate_hz / sc_.trace_hz));
  std::array<double, 4> sticks{};
  std::int64_t seq = 0;
  std::uint64_t next_id = 1;
  std::uint64_t cursor = 0;
  std::size_t next_event = 0;
  std::int64_t window_cycles = 0, held_cycles = 0;
  double mean_n = 0, mean_e = 0;
  control::ControlSnapshot snap;

  auto command = [&](control::ControlCommand c) {
    c.id = next_id++;
    loop.submit(c);
  };
  auto apply = [&](const ScenarioEvent& e) {
    using K = ScenarioEvent::Kind;
    using CK = control::ControlCommand::Kind;
    control::ControlCommand c;
    switch (e.kind) {
      case K::kArm:
        c.kind = CK::kArm;
        command(c);
        break;
      case K::kDisarm:
        c.kind = CK::kDisarm;
        command(c);
        break;
      case K::kSetMode:
        c.kind = CK::kSetMode;
        c.mode = *control::control_mode_from_string(e.mode);
        command(c);
        break;
      case K::kSticks:
        sticks = e.sticks;
        break;
      case K::kCurrent:
        sim.set_current_ned({e.vec[0], e.vec[1], e.vec[2]});
        break;
      case K::kGusts:
        sim.set_gusts(e.gust_sigma_m_s, e.gust_time_s, e.gust_clip_m_s);
        break;
      case K::kThrusterFail:
      case K::kThrusterRepair:
        if (!sim.set_thruster_failed(e.thruster, e.kind == K::kThrusterFail)) {
          throw ScenarioError("scenario '" + sc_.name + "': thruster " +
                              std::to_string(e.thruster) + " does not exist (0-" +
                              std::to_string(vehicle.layout().size() - 1) + ")");
        }
        break;
      case K::kThrusterDisable:
      case K::kThrusterEnable:
        c.kind = CK::kSetThrusterEnabled;
        c.thruster = e.thruster;
        c.enabled = e.kind == K::kThrusterEnable;
        command(c);
        break;
      case K::kSensor:
        if (e.sensor == "dvl") sim.set_dvl_working(e.working);
        if (e.sensor == "usbl") sim.set_usbl_working(e.working);
        break;
      case K::kUsblBias:
        sim.set_usbl_bias_ned({e.vec[0], e.vec[1], e.vec[2]});
        break;
      case K::kSeabed:
        if (odometer != nullptr) {
          odometer->set_scene(seabed_scene(sc_.seabed_depth_m, e.texture == "bare"));
        }
        break;
      case K::kFault:
      case K::kClearFault:
        c.kind = e.kind == K::kFault ? CK::kSetFault : CK::kClearFault;
        c.fault = e.fault;
        c.fault_params = e.fault_params;
        command(c);
        break;
    }
  };

  for (std::int64_t k = 0; k <= cycles; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (next_event < sc_.events.size() && sc_.events[next_event].t_s <= t + 1e-9) {
      apply(sc_.events[next_event++]);
    }
    // The scripted pilot: a fresh snapshot every cycle, as a console at the loop rate.
    control::ControlCommand in;
    in.kind = control::ControlCommand::Kind::kInput;
    in.input.seq = ++seq;
    in.input.t_rx_mono_ns = clock.now_mono_ns();
    in.input.axis_count = 4;
    in.input.axes[0] = sticks[3];
    in.input.axes[1] = sticks[2];
    in.input.axes[2] = sticks[1];
    in.input.axes[3] = -sticks[0];
    loop.submit(in);
    if (k > 0) clock.advance_ns(period_ns);
    loop.step();
    loop.snapshots().read(snap);

    while (cursor < loop.events().head()) {
      control::ControlEvent ev;
      if (!loop.events().read(++cursor, ev)) continue;
      using EK = control::ControlEvent::Kind;
      if (ev.kind == EK::kCommandResult && !ev.ok) {
        rep.refused.push_back({t, std::string(ev.code_str()), std::string(ev.message_str())});
      } else if (ev.kind == EK::kAlert) {
        // A cleared alert is in the report too: when the condition ended is part of the story.
        rep.alerts.push_back(
            {t, std::string(ev.code_str()),
             (ev.alert_active ? "" : "cleared: ") + std::string(ev.message_str())});
      }
    }

    const sim::BodyState& truth = sim.truth();
    const Eigen::Vector2d sp(snap.north_setpoint_m, snap.east_setpoint_m);
    const Eigen::Vector2d est(snap.state.position_ned[0], snap.state.position_ned[1]);
    const Eigen::Vector2d tru(truth.position_ned.x(), truth.position_ned.y());
    const double yaw = true_yaw(truth);
    const auto& alloc = vehicle.allocation().last();
    const bool saturated =
        snap.armed && !snap.input_stale && (alloc.weighted_error > 0.01 || alloc.current_limited);
    const double power = snap.state.bus_voltage_v * snap.state.bus_current_a;

    if (t >= sc_.window_start_s - 1e-9 && t <= sc_.window_end_s + 1e-9) {
      ++window_cycles;
      if (k > 0) rep.energy_j += power * dt;
      if (saturated) rep.time_saturated_s += dt;
      if (snap.position_held) {
        ++held_cycles;
        rep.control_horizontal_m.add((est - sp).norm());
        rep.truth_horizontal_m.add((tru - sp).norm());
        mean_n += tru.x() - sp.x();
        mean_e += tru.y() - sp.y();
      }
      if (snap.depth_held) rep.depth_m.add(truth.position_ned.z() - snap.depth_setpoint_m);
      if (snap.heading_held) {
        rep.yaw_deg.add(core::wrap_pi(yaw - snap.heading_setpoint_rad) * kDegPerRad);
      }
    }
    if (trace != nullptr && k % trace_every == 0) {
      TraceRow r;
      r.t_s = t;
      r.mode = static_cast<int>(snap.mode);
      for (int i = 0; i < 3; ++i) {
        r.truth_ned_m[static_cast<std::size_t>(i)] = truth.position_ned[i];
        r.estimate_ned_m[static_cast<std::size_t>(i)] =
            snap.state.position_ned[static_cast<std::size_t>(i)];
      }
      r.setpoint_ned_m = {sp.x(), sp.y(), snap.depth_setpoint_m};
      r.position_held = snap.position_held;
      r.truth_yaw_deg = yaw * kDegPerRad;
      r.yaw_setpoint_deg = snap.heading_setpoint_rad * kDegPerRad;
      r.control_error_m = snap.position_held ? (est - sp).norm() : 0.0;
      r.truth_error_m = snap.position_held ? (tru - sp).norm() : 0.0;
      r.nav_sigma_m = snap.nav_sigma_m;
      const Eigen::Vector3d c = sim.current_ned();
      r.current_ne_m_s = {c.x(), c.y()};
      r.bus_power_w = power;
      r.wrench_demand = snap.wrench_demand;
      r.saturated = saturated;
      trace->push_back(r);
    }
  }
  rep.held_fraction =
      window_cycles > 0 ? static_cast<double>(held_cycles) / static_cast<double>(window_cycles) : 0;
  if (held_cycles > 0) {
    rep.truth_mean_offset_ne_m = {mean_n / static_cast<double>(held_cycles),
                                  mean_e / static_cast<double>(held_cycles)};
  }
  const double window = sc_.window_end_s - sc_.window_start_s;
  rep.mean_power_w = window > 0 ? rep.energy_j / window : 0;
  rep.final_mode = std::string(control::to_string(snap.mode));
  rep.final_armed = snap.armed;
  rep.usbl_accepted = loop.navigation().usbl_accepted;
  rep.usbl_rejected = loop.navigation().usbl_rejected;
  if (odometer != nullptr) {
    rep.visual_frames = odometer->frames();
    rep.visual_trusted_frames = odometer->trusted_frames();
  }
  return rep;
}

}  // namespace scorpion::vehicle::scenario
