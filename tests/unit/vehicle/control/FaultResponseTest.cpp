// Every vehicle fault of the simulator, injected through the control loop's queue as scorpiond
// does it, seen the way the real vehicle would see it: in the sensors, then as the supervisor's
// alert (code, severity, what to do), and the vehicle's response; clearing it clears the alert.
// Simulated time on a ManualClock, so each case is deterministic.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "vehicle/rig/VehicleRig.hpp"

using namespace scorpion::vehicle;
using control::ControlCommand;
using control::ControlEvent;
using control::ControlMode;
using safety::AlertSeverity;
using sim::faults::FaultKind;

namespace {

class Rig {
 public:
  explicit Rig(const std::string& profile = "dvl", bool surface_on_leak = false) {
    rig::RigConfig c;
    c.sim.initial_depth_m = 3.0;
    c.sim.seabed_depth_m = 30;
    c.sim.sensor_profile = profile;
    c.control.surface_on_leak = surface_on_leak;
    rig_ = std::make_unique<rig::VehicleRig>(c, std::make_unique<core::ManualClock>(1'000'000'000));
    rig_->configure();
  }
  void step() {
    ControlCommand in;
    in.kind = ControlCommand::Kind::kInput;
    in.input.seq = ++seq_;
    in.input.t_rx_mono_ns = rig_->manual_clock()->now_mono_ns();
    in.input.axis_count = 4;
    in.input.axes[3] = -surge_;
    ASSERT_TRUE(rig_->loop().submit(in));
    rig_->manual_clock()->advance_ns(5'000'000);
    rig_->loop().step();
    collect();
  }
  void run(double s) {
    for (int i = 0; i < static_cast<int>(s * 200); ++i) step();
  }
  // Where the events are now: a command's cycle may already carry the alert it causes.
  [[nodiscard]] std::size_t mark() const { return events_.size(); }
  // Runs until the alert is raised (or cleared: active false), at most max_s; returns when (a
  // step if it came with events since `from` already).
  double until(const std::string& code, bool active, double max_s,
               std::size_t from = static_cast<std::size_t>(-1)) {
    if (from == static_cast<std::size_t>(-1)) from = events_.size();
    for (std::size_t k = from; k < events_.size(); ++k) {
      const auto& e = events_[k];
      if (e.kind == ControlEvent::Kind::kAlert && e.code_str() == code &&
          e.alert_active == active) {
        return 0.005;
      }
    }
    for (int i = 0; i < static_cast<int>(max_s * 200); ++i) {
      step();
      for (std::size_t k = from; k < events_.size(); ++k) {
        const auto& e = events_[k];
        if (e.kind == ControlEvent::Kind::kAlert && e.code_str() == code &&
            e.alert_active == active) {
          return static_cast<double>(i + 1) / 200;
        }
      }
    }
    return -1;
  }
  const ControlEvent* alert(const std::string& code) const {
    for (auto it = events_.rbegin(); it != events_.rend(); ++it) {
      if (it->kind == ControlEvent::Kind::kAlert && it->code_str() == code) return &*it;
    }
    return nullptr;
  }
  bool command(ControlCommand c) {
    c.id = ++ids_;
    EXPECT_TRUE(rig_->loop().submit(c));
    const std::uint64_t id = c.id;
    for (int i = 0; i < 4; ++i) {
      step();
      for (const auto& e : events_) {
        if (e.kind == ControlEvent::Kind::kCommandResult && e.command_id == id) {
          last_result_ = e;
          return e.ok;
        }
      }
    }
    return false;
  }
  bool fault(FaultKind k, std::array<double, 2> params) {
    ControlCommand c;
    c.kind = ControlCommand::Kind::kSetFault;
    c.fault = k;
    c.fault_params = params;
    return command(c);
  }
  bool fault(FaultKind k) { return fault(k, sim::faults::default_params(k)); }
  bool clear(FaultKind k) {
    ControlCommand c;
    c.kind = ControlCommand::Kind::kClearFault;
    c.fault = k;
    return command(c);
  }
  void arm(ControlMode mode) {
    run(0.5);  // fresh input first: arming is refused on stale input
    ControlCommand c;
    c.kind = ControlCommand::Kind::kArm;
    ASSERT_TRUE(command(c));
    c.kind = ControlCommand::Kind::kSetMode;
    c.mode = mode;
    ASSERT_TRUE(command(c));
  }
  control::ControlSnapshot snap() const {
    control::ControlSnapshot s;
    rig_->loop().snapshots().read(s);
    return s;
  }
  backend::SimBackend& sim() { return *rig_->sim(); }
  double surge_ = 0;
  ControlEvent last_result_{};

 private:
  void collect() {
    while (cursor_ < rig_->loop().events().head()) {
      ControlEvent e;
      if (rig_->loop().events().read(++cursor_, e)) events_.push_back(e);
    }
  }
  std::unique_ptr<rig::VehicleRig> rig_;
  std::int64_t seq_ = 0;
  std::uint64_t ids_ = 0;
  std::uint64_t cursor_ = 0;
  std::vector<ControlEvent> events_;
};

bool says(const ControlEvent* e, const std::string& words) {
  return e != nullptr && std::string(e->message_str()).find(words) != std::string::npos;
}

TEST(FaultResponse, AHealthyDiveRaisesNoHealthAlert) {
  Rig r("usbl");
  r.arm(ControlMode::kDepthHold);
  r.surge_ = 0.5;
  r.run(30);
  for (const char* code :
       {"leak",         "hull_pressure",       "hull_humidity", "hull_temperature", "low_voltage",
        "over_current", "current_unexplained", "depth_frozen",  "depth_noisy",      "heading_drift",
        "dvl_lost",     "usbl_lost",           "thruster_0",    "thruster_1",       "thruster_2",
        "thruster_3",   "thruster_4",          "thruster_5",    "thruster_6",       "thruster_7"}) {
    EXPECT_EQ(r.alert(code), nullptr) << code << ": " << r.alert(code)->message_str();
  }
}

TEST(FaultResponse, LeakProbeDebouncedThenCriticalWithPressureAndHumidityRising) {
  Rig r;
  r.run(1);
  ASSERT_TRUE(r.fault(FaultKind::kLeak));
  const double t = r.until("leak", true, 5);
  // Water reaches the probe after 1 s, which must read wet for 200 ms.
  EXPECT_GE(t, 1.15);
  EXPECT_LE(t, 1.3);
  const auto* a = r.alert("leak");
  EXPECT_EQ(a->severity, AlertSeverity::kCritical);
  EXPECT_TRUE(says(a, "surface now"));
  EXPECT_TRUE(r.snap().state.leak);
  EXPECT_GT(r.until("hull_humidity", true, 30), 0);
  EXPECT_GT(r.until("hull_pressure", true, 30), 0);
  EXPECT_GT(r.snap().state.internal_humidity_pct, 70);
  ASSERT_TRUE(r.clear(FaultKind::kLeak));
  // The probe dries for 2 s before the leak clears.
  const double dry = r.until("leak", false, 5);
  EXPECT_GE(dry, 1.9);
  EXPECT_FALSE(r.snap().state.leak);
}

TEST(FaultResponse, SurfaceOnLeakTakesTheVehicleUpWhenConfigured) {
  Rig r("dvl", true);
  r.arm(ControlMode::kStabilize);
  r.run(1);
  const auto m = r.mark();
  ASSERT_TRUE(r.fault(FaultKind::kLeak));
  ASSERT_GT(r.until("auto_surface", true, 5, m), 0);
  r.run(0.01);  // the response acts after that cycle's snapshot
  EXPECT_EQ(r.snap().mode, ControlMode::kDepthHold);
  EXPECT_DOUBLE_EQ(r.snap().depth_setpoint_m, 0.0);
  r.run(20);
  EXPECT_LT(r.sim().truth().position_ned.z(), 0.5);
}

TEST(FaultResponse, ThrusterFailureIsFoundFromDeliveredThrust) {
  Rig r;
  r.arm(ControlMode::kManual);
  r.surge_ = 0.6;
  r.run(2);
  ASSERT_GT(std::abs(r.snap().thrust_cmd_n[0]), 5.0);
  ASSERT_TRUE(r.fault(FaultKind::kThrusterFailure, {0, 0}));
  const double t = r.until("thruster_0", true, 3);
  EXPECT_GT(t, 0.7);
  EXPECT_LT(t, 1.2);
  EXPECT_EQ(r.alert("thruster_0")->severity, AlertSeverity::kCritical);
  EXPECT_TRUE(says(r.alert("thruster_0"), "thruster 0 delivers no thrust"));
  EXPECT_DOUBLE_EQ(r.snap().state.thrust_n[0], 0.0);
  // Taking it out of the plan, as the alert says: the others carry on.
  ControlCommand off;
  off.kind = ControlCommand::Kind::kSetThrusterEnabled;
  off.thruster = 0;
  off.enabled = false;
  ASSERT_TRUE(r.command(off));
  r.run(1);
  EXPECT_DOUBLE_EQ(r.snap().thrust_cmd_n[0], 0.0);
  EXPECT_GT(r.sim().truth().nu.x(), 0.1);  // still going forward
  const auto m = r.mark();
  ASSERT_TRUE(r.clear(FaultKind::kThrusterFailure));
  off.enabled = true;
  ASSERT_TRUE(r.command(off));
  EXPECT_GT(r.until("thruster_0", false, 3, m), 0);
}

TEST(FaultResponse, ReducedThrustIsAWarning) {
  Rig r;
  r.arm(ControlMode::kManual);
  r.surge_ = 0.6;
  r.run(2);
  ASSERT_TRUE(r.fault(FaultKind::kThrusterReduced, {1, 0.4}));
  ASSERT_GT(r.until("thruster_1", true, 3), 0);
  EXPECT_EQ(r.alert("thruster_1")->severity, AlertSeverity::kWarning);
  EXPECT_TRUE(says(r.alert("thruster_1"), "delivers only 40 %"));
}

TEST(FaultResponse, VoltageSagAndOverCurrent) {
  Rig r;
  r.run(1);
  ASSERT_TRUE(r.fault(FaultKind::kVoltageSag, {1.5, 0}));
  EXPECT_GT(r.until("low_voltage", true, 4), 1.9);  // held for 2 s first
  EXPECT_EQ(r.alert("low_voltage")->severity, AlertSeverity::kWarning);
  EXPECT_NEAR(r.snap().state.bus_voltage_v, 10.5, 0.1);
  auto m = r.mark();
  ASSERT_TRUE(r.clear(FaultKind::kVoltageSag));
  EXPECT_GT(r.until("low_voltage", false, 1, m), 0);
  ASSERT_TRUE(r.fault(FaultKind::kOverCurrent, {40, 0}));
  EXPECT_GT(r.until("current_unexplained", true, 3), 0.9);
  EXPECT_TRUE(says(r.alert("current_unexplained"), "40 A more"));
}

TEST(FaultResponse, HullHeatingWarnsThenIsCritical) {
  Rig r;
  r.run(1);
  ASSERT_TRUE(r.fault(FaultKind::kHullHeating, {120, 0}));  // 2 C/s: 25 -> 45 C in 10 s
  const double warn = r.until("hull_temperature", true, 15);
  EXPECT_NEAR(warn, 10, 0.2);
  EXPECT_EQ(r.alert("hull_temperature")->severity, AlertSeverity::kWarning);
  EXPECT_GT(r.until("hull_temperature", true, 10), 0);  // 55 C
  EXPECT_EQ(r.alert("hull_temperature")->severity, AlertSeverity::kCritical);
  // The sealed gas's pressure rose with it (p proportional to T).
  EXPECT_GT(r.snap().state.internal_pressure_pa, 101000 * (273.15 + 54) / (273.15 + 25));
}

TEST(FaultResponse, DepthSensorFrozenOrNoisyMakesDepthHoldUntrustworthy) {
  Rig r;
  r.run(1);
  ASSERT_TRUE(r.fault(FaultKind::kDepthFrozen));
  const double t = r.until("depth_frozen", true, 4);
  EXPECT_GT(t, 1.9);
  EXPECT_LT(t, 2.2);
  EXPECT_TRUE(says(r.alert("depth_frozen"), "depth hold cannot be trusted"));
  const auto m = r.mark();
  ASSERT_TRUE(r.clear(FaultKind::kDepthFrozen));
  EXPECT_GT(r.until("depth_frozen", false, 1, m), 0);
  ASSERT_TRUE(r.fault(FaultKind::kDepthNoisy, {0.3, 0}));
  EXPECT_GT(r.until("depth_noisy", true, 3), 0);
}

TEST(FaultResponse, ImuDriftIsCaughtAgainstTheGyro) {
  Rig r;
  r.run(1);
  ASSERT_TRUE(r.fault(FaultKind::kImuDrift, {30, 0}));
  const double t = r.until("heading_drift", true, 20);
  EXPECT_GT(t, 3);
  EXPECT_LT(t, 12);
}

TEST(FaultResponse, DvlAndUsblDropouts) {
  Rig r("usbl");
  r.run(5);
  ASSERT_TRUE(r.fault(FaultKind::kDvlDropout));
  EXPECT_NEAR(r.until("dvl_lost", true, 3), 1.0, 0.15);
  EXPECT_FALSE(r.snap().state.dvl_valid);
  ASSERT_TRUE(r.fault(FaultKind::kUsblDropout));
  EXPECT_GT(r.until("usbl_lost", true, 5), 2.0);
  const auto m = r.mark();
  ASSERT_TRUE(r.clear(FaultKind::kDvlDropout));
  EXPECT_GT(r.until("dvl_lost", false, 2, m), 0);
}

TEST(FaultResponse, BadParametersAndServerFaultsAreRefused) {
  Rig r;
  r.run(0.1);
  EXPECT_FALSE(r.fault(FaultKind::kThrusterFailure, {8, 0}));  // 8 thrusters: 0-7
  EXPECT_EQ(r.last_result_.code_str(), "bad_fault");
  EXPECT_FALSE(r.fault(FaultKind::kThrusterReduced, {1, 1.5}));
  EXPECT_FALSE(r.fault(FaultKind::kCameraLost));  // the server's, not the vehicle's
  EXPECT_EQ(r.snap().faults.count(), 0);
  ASSERT_TRUE(r.fault(FaultKind::kLeak, {500, 0}));
  r.run(0.1);
  EXPECT_TRUE(r.snap().faults_supported);
  EXPECT_TRUE(r.snap().faults.active(FaultKind::kLeak));
  EXPECT_DOUBLE_EQ(r.snap().faults.param(FaultKind::kLeak, 0), 500);
}

}  // namespace
