#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "vehicle/core/VehicleState.hpp"
#include "vehicle/safety/AlertSeverity.hpp"
#include "vehicle/safety/SupervisorThresholds.hpp"
#include "vehicle/safety/ThresholdLevel.hpp"

namespace scorpion::vehicle::safety {

// What the supervisor looks at in one control cycle.
struct SupervisorInput {
  const core::VehicleState* state = nullptr;
  bool armed = false;
  // The backend reports each thruster's delivered thrust and we allocate (the simulator, a
  // direct vehicle with ESC telemetry); an autopilot that mixes for itself does not.
  bool thrust_feedback = false;
  int thruster_count = 0;
  const std::array<double, core::kMaxThrusters>* thrust_cmd_n = nullptr;
  double thrusters_current_a = 0;  // what the thrusters' own tables say they draw
};

// An alert raised (or escalated, or lowered) or cleared. Fixed-size text, never allocated.
struct AlertChange {
  bool active = true;
  AlertSeverity severity = AlertSeverity::kWarning;
  std::array<char, 32> code{};
  std::array<char, 200> message{};
  [[nodiscard]] std::string_view code_str() const { return code.data(); }
  [[nodiscard]] std::string_view message_str() const { return message.data(); }
};

// The vehicle's health rules in one place: each cycle it judges the sensors' readings (leak,
// hull pressure, humidity and temperature, bus voltage and current, a stuck or noisy depth
// sensor, a heading that drifts against the gyro, DVL and USBL silence, each thruster's
// delivered against commanded thrust) and returns what changed: an alert raised with a message
// that says what to do, escalated, lowered or cleared. Pure: times come in, nothing allocates.
class AlertSupervisor {
 public:
  explicit AlertSupervisor(const SupervisorThresholds& t);
  void set_thresholds(const SupervisorThresholds& t);
  [[nodiscard]] const SupervisorThresholds& thresholds() const { return t_; }

  std::span<const AlertChange> update(const SupervisorInput& in, std::int64_t now_ns);
  // The level of an alert now (for tests and the scenario report): kNone when not raised.
  [[nodiscard]] Level level(std::string_view code) const;

 private:
  enum Rule {
    kLeak,
    kPressure,
    kHumidity,
    kTemperature,
    kVoltage,
    kCurrent,
    kUnexplained,
    kDepthFrozen,
    kDepthNoisy,
    kHeading,
    kDvl,
    kUsbl,
    kThruster0,
    kRuleCount = kThruster0 + core::kMaxThrusters
  };
  // Records the rule's level; a change is written out with this code and message.
  void report(int rule, Level level, std::string_view code, const char* fmt, ...)
      __attribute__((format(printf, 5, 6)));
  void depth(const core::VehicleState& s, std::int64_t now_ns);
  void heading(const core::VehicleState& s, std::int64_t now_ns);
  void position_sources(const core::VehicleState& s, std::int64_t now_ns);
  void thrusters(const SupervisorInput& in, std::int64_t now_ns);
  void power(const SupervisorInput& in, std::int64_t now_ns);
  void hull(const core::VehicleState& s, std::int64_t now_ns);

  SupervisorThresholds t_;
  std::array<Level, kRuleCount> levels_{};
  std::array<AlertChange, kRuleCount> changes_{};
  std::size_t change_count_ = 0;

  ThresholdLevel temperature_;
  ThresholdLevel pressure_;
  ThresholdLevel humidity_;
  ThresholdLevel voltage_;
  ThresholdLevel current_;
  ThresholdLevel unexplained_;
  bool have_baseline_ = false;
  double baseline_pressure_pa_ = 0;

  bool have_depth_ = false;
  double depth_last_ = 0;
  double depth_prev_ = 0;
  int depth_samples_ = 0;
  std::int64_t depth_changed_ns_ = 0;
  double depth_d2_mean_sq_ = 0;  // running mean of the squared second difference

  bool have_heading_ = false;
  double yaw_last_ = 0;
  std::int64_t heading_last_ns_ = 0;
  double heading_error_rad_ = 0;  // AHRS heading change minus the gyro's, forgetting slowly

  bool dvl_seen_ = false;
  std::int64_t dvl_last_valid_ns_ = 0;
  bool usbl_seen_ = false;
  std::int64_t usbl_last_valid_ns_ = 0;

  std::array<std::int64_t, core::kMaxThrusters> thruster_bad_since_ns_{};
  std::array<Level, core::kMaxThrusters> thruster_pending_{};
};

}  // namespace scorpion::vehicle::safety
