#include "vehicle/safety/AlertSupervisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "vehicle/core/Euler.hpp"

namespace scorpion::vehicle::safety {

namespace {
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
std::int64_t ns(double s) {
  return static_cast<std::int64_t>(s * 1e9);
}
double seconds(std::int64_t t) {
  return static_cast<double>(t) * 1e-9;
}
AlertSeverity severity(Level l) {
  return l == Level::kCritical ? AlertSeverity::kCritical : AlertSeverity::kWarning;
}
}  // namespace

AlertSupervisor::AlertSupervisor(const SupervisorThresholds& t)
    : t_(t),
      temperature_(true, 0, 0, 0, 0),
      pressure_(true, 0, 0, 0, 0),
      humidity_(true, 0, 0, 0, 0),
      voltage_(false, 0, 0, 0, 0),
      current_(true, 0, 0, 0, 0),
      unexplained_(true, 0, 0, 0, 0) {
  set_thresholds(t);
}

void AlertSupervisor::set_thresholds(const SupervisorThresholds& t) {
  t_ = t;
  temperature_.set(t.hull_temperature_warn_c, t.hull_temperature_critical_c,
                   t.hull_temperature_hysteresis_c, 0);
  pressure_.set(t.hull_pressure_rise_warn_pa, t.hull_pressure_rise_critical_pa,
                t.hull_pressure_hysteresis_pa, 0);
  // Humidity has a warning only: the leak probe is the critical signal.
  humidity_.set(t.hull_humidity_warn_pct, 1e9, t.hull_humidity_hysteresis_pct, 0);
  voltage_.set(t.voltage_warn_v, t.voltage_critical_v, t.voltage_hysteresis_v,
               ns(t.voltage_hold_s));
  current_.set(t.current_warn_a, t.current_critical_a, 0.05 * t.current_warn_a,
               ns(t.current_hold_s));
  unexplained_.set(t.current_unexplained_a, 1e9, 0.3 * t.current_unexplained_a,
                   ns(t.current_hold_s));
}

void AlertSupervisor::report(int rule, Level level, std::string_view code, const char* fmt, ...) {
  auto& now = levels_[static_cast<std::size_t>(rule)];
  if (level == now || change_count_ >= changes_.size()) return;
  now = level;
  AlertChange& c = changes_[change_count_++];
  c.active = level != Level::kNone;
  c.severity = c.active ? severity(level) : AlertSeverity::kInfo;
  const std::size_t n = std::min(code.size(), c.code.size() - 1);
  std::memcpy(c.code.data(), code.data(), n);
  c.code[n] = '\0';
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(c.message.data(), c.message.size(), fmt, args);
  va_end(args);
}

Level AlertSupervisor::level(std::string_view code) const {
  static constexpr std::array<std::string_view, kThruster0> kCodes = {"leak",
                                                                      "hull_pressure",
                                                                      "hull_humidity",
                                                                      "hull_temperature",
                                                                      "low_voltage",
                                                                      "over_current",
                                                                      "current_unexplained",
                                                                      "depth_frozen",
                                                                      "depth_noisy",
                                                                      "heading_drift",
                                                                      "dvl_lost",
                                                                      "usbl_lost"};
  for (std::size_t i = 0; i < kCodes.size(); ++i) {
    if (kCodes[i] == code) return levels_[i];
  }
  for (int i = 0; i < core::kMaxThrusters; ++i) {
    char c[32];
    std::snprintf(c, sizeof c, "thruster_%d", i);
    const int rule = kThruster0 + i;
    if (code == c) return levels_[static_cast<std::size_t>(rule)];
  }
  return Level::kNone;
}

std::span<const AlertChange> AlertSupervisor::update(const SupervisorInput& in,
                                                     std::int64_t now_ns) {
  change_count_ = 0;
  if (in.state == nullptr) return {};
  const core::VehicleState& s = *in.state;

  report(kLeak, s.leak ? Level::kCritical : Level::kNone, "leak",
         s.leak ? "water in the hull (the leak probe is wet): surface now and recover the "
                  "vehicle; cut the power before opening the tube"
                : "the leak probe is dry again; inspect the seals before the next dive");
  hull(s, now_ns);
  power(in, now_ns);
  depth(s, now_ns);
  heading(s, now_ns);
  position_sources(s, now_ns);
  thrusters(in, now_ns);
  return {changes_.data(), change_count_};
}

void AlertSupervisor::hull(const core::VehicleState& s, std::int64_t now_ns) {
  // The sealed tube's pressure at start-up is the reference: its absolute value depends on the
  // day it was closed.
  if (!have_baseline_) {
    have_baseline_ = true;
    baseline_pressure_pa_ = s.internal_pressure_pa;
  }
  const double rise = s.internal_pressure_pa - baseline_pressure_pa_;
  const Level p = pressure_.update(rise, now_ns);
  report(kPressure, p, "hull_pressure",
         p == Level::kNone ? "hull pressure back to normal (%.1f kPa above its sealed value)"
                           : "hull pressure %.1f kPa above its sealed value: water coming in or "
                             "heat; surface and check the seals",
         rise / 1000);
  if (s.internal_humidity_pct >= 0) {
    const Level h = humidity_.update(s.internal_humidity_pct, now_ns);
    report(kHumidity, h, "hull_humidity",
           h == Level::kNone ? "hull humidity back to %.0f %%"
                             : "hull humidity %.0f %%: water may be getting in; surface and check "
                               "the seals",
           s.internal_humidity_pct);
  }
  const Level t = temperature_.update(s.internal_temperature_c, now_ns);
  report(kTemperature, t, "hull_temperature",
         t == Level::kNone      ? "electronics back to %.1f C"
         : t == Level::kWarning ? "electronics at %.1f C: reduce thrust and watch it; surface "
                                  "if it keeps rising"
                                : "electronics at %.1f C, past the critical limit: surface and "
                                  "power down before they fail",
         s.internal_temperature_c);
}

void AlertSupervisor::power(const SupervisorInput& in, std::int64_t now_ns) {
  const core::VehicleState& s = *in.state;
  if (s.bus_voltage_v > 0) {  // 0: the backend has no voltage sensor
    const Level v = voltage_.update(s.bus_voltage_v, now_ns);
    report(kVoltage, v, "low_voltage",
           v == Level::kNone      ? "bus voltage back to %.1f V"
           : v == Level::kWarning ? "bus voltage low (%.1f V): thrust is limited; plan to "
                                    "surface"
                                  : "bus voltage critical (%.1f V): surface now while there is "
                                    "power",
           s.bus_voltage_v);
  }
  const Level c = current_.update(s.bus_current_a, now_ns);
  report(kCurrent, c, "over_current",
         c == Level::kNone ? "bus current back to %.0f A"
                           : "bus current %.0f A over its limit: reduce thrust; if it stays "
                             "high, check for a short",
         s.bus_current_a);
  if (in.thrust_feedback) {
    const double extra = s.bus_current_a - in.thrusters_current_a;
    const Level u = unexplained_.update(extra, now_ns);
    report(kUnexplained, u, "current_unexplained",
           u == Level::kNone ? "bus current explained by the thrusters again (%.0f A over)"
                             : "the bus draws %.0f A more than the thrusters explain: a short or "
                               "water on a connector; surface and check",
           extra);
  }
}

void AlertSupervisor::depth(const core::VehicleState& s, std::int64_t now_ns) {
  if (!have_depth_) {
    have_depth_ = true;
    depth_last_ = depth_prev_ = s.depth_m;
    depth_changed_ns_ = now_ns;
    return;
  }
  if (s.depth_m != depth_last_) {
    // A new reading: its second difference is noise (a hull cannot jerk by centimetres
    // between two 25 Hz readings); sigma = rms(d2) / sqrt(6).
    if (depth_samples_ >= 1) {
      const double d2 = s.depth_m - 2 * depth_last_ + depth_prev_;
      const double a = depth_samples_ < 20 ? 1.0 / (depth_samples_ + 1) : 0.05;
      depth_d2_mean_sq_ += a * (d2 * d2 - depth_d2_mean_sq_);
    }
    ++depth_samples_;
    depth_prev_ = depth_last_;
    depth_last_ = s.depth_m;
    depth_changed_ns_ = now_ns;
  }
  const double frozen_s = seconds(now_ns - depth_changed_ns_);
  const bool frozen = frozen_s >= t_.depth_frozen_s;
  report(kDepthFrozen, frozen ? Level::kWarning : Level::kNone, "depth_frozen",
         frozen ? "the depth sensor's reading has not changed for %.0f s: depth hold cannot be "
                  "trusted; fly in manual or stabilize and check the depth sensor"
                : "the depth sensor's reading moves again (after %.0f s)",
         frozen_s);
  const double sigma = std::sqrt(depth_d2_mean_sq_ / 6);
  const Level prev = levels_[kDepthNoisy];
  const bool noisy =
      depth_samples_ >= 10 && (prev == Level::kNone ? sigma >= t_.depth_noise_warn_m
                                                    : sigma >= 0.6 * t_.depth_noise_warn_m);
  report(kDepthNoisy, noisy ? Level::kWarning : Level::kNone, "depth_noisy",
         noisy ? "depth readings jump by about %.2f m: depth hold cannot be trusted; fly in "
                 "manual or stabilize and check the depth sensor"
               : "depth readings steady again (noise %.3f m)",
         sigma);
}

void AlertSupervisor::heading(const core::VehicleState& s, std::int64_t now_ns) {
  const auto rpy = core::euler_zyx_from_quaternion(s.attitude_wxyz);
  if (!have_heading_) {
    have_heading_ = true;
    yaw_last_ = rpy[2];
    heading_last_ns_ = now_ns;
    return;
  }
  const double dt = seconds(now_ns - heading_last_ns_);
  heading_last_ns_ = now_ns;
  if (dt <= 0) return;
  // The heading rate the gyro implies (ZYX Euler kinematics), against the AHRS's heading.
  const double cos_pitch = std::cos(rpy[1]);
  const double yaw_rate =
      std::abs(cos_pitch) > 0.1
          ? (s.rates_body[1] * std::sin(rpy[0]) + s.rates_body[2] * std::cos(rpy[0])) / cos_pitch
          : 0.0;
  const double ahrs_change = core::wrap_pi(rpy[2] - yaw_last_);
  yaw_last_ = rpy[2];
  heading_error_rad_ =
      std::exp(-dt / t_.heading_window_s) * heading_error_rad_ + (ahrs_change - yaw_rate * dt);
  const double err_deg = std::abs(heading_error_rad_) * kDegPerRad;
  const Level prev = levels_[kHeading];
  const bool drifting = prev == Level::kNone ? err_deg >= t_.heading_drift_warn_deg
                                             : err_deg >= 0.5 * t_.heading_drift_warn_deg;
  report(kHeading, drifting ? Level::kWarning : Level::kNone, "heading_drift",
         drifting ? "the heading drifts against the gyro (%.1f deg over the last seconds): "
                    "compass interference or a failing AHRS; heading hold follows the drift"
                  : "heading and gyro agree again (%.1f deg)",
         err_deg);
}

void AlertSupervisor::position_sources(const core::VehicleState& s, std::int64_t now_ns) {
  if (s.dvl_valid) {
    dvl_seen_ = true;
    dvl_last_valid_ns_ = now_ns;
  }
  const bool dvl_lost = dvl_seen_ && seconds(now_ns - dvl_last_valid_ns_) >= t_.dvl_lost_s;
  if (dvl_lost) {
    report(kDvl, Level::kWarning, "dvl_lost",
           "the DVL reports no bottom lock for %.0f s: station keeping has lost its velocity "
           "source; fly by hand or move closer to the seabed",
           seconds(now_ns - dvl_last_valid_ns_));
  } else {
    report(kDvl, Level::kNone, "dvl_lost", "the DVL has bottom lock again");
  }
  if (s.usbl_valid) {
    usbl_seen_ = true;
    usbl_last_valid_ns_ = now_ns;
  }
  const bool usbl_lost = usbl_seen_ && seconds(now_ns - usbl_last_valid_ns_) >= t_.usbl_lost_s;
  if (usbl_lost) {
    report(kUsbl, Level::kWarning, "usbl_lost",
           "no USBL fix for %.0f s: the position drifts on dead reckoning; check the USBL link",
           seconds(now_ns - usbl_last_valid_ns_));
  } else {
    report(kUsbl, Level::kNone, "usbl_lost", "USBL fixes again");
  }
}

void AlertSupervisor::thrusters(const SupervisorInput& in, std::int64_t now_ns) {
  if (!in.thrust_feedback || in.thrust_cmd_n == nullptr) return;
  const core::VehicleState& s = *in.state;
  const int n = std::min({in.thruster_count, s.thruster_count, core::kMaxThrusters});
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double cmd = (*in.thrust_cmd_n)[k];
    const int rule = kThruster0 + i;
    const Level now = levels_[static_cast<std::size_t>(rule)];
    // Only a thruster asked for real thrust can be judged; the verdict stands until then.
    if (!in.armed || std::abs(cmd) < t_.thruster_min_command_n) {
      thruster_pending_[k] = now;
      continue;
    }
    const double fraction = std::max(0.0, s.thrust_n[k] * (cmd > 0 ? 1 : -1) / std::abs(cmd));
    Level seen = Level::kNone;
    if (fraction < t_.thruster_dead_fraction) {
      seen = Level::kCritical;
    } else if (fraction < t_.thruster_weak_fraction) {
      seen = Level::kWarning;
    } else if (now != Level::kNone && fraction < 0.5 * (1 + t_.thruster_weak_fraction)) {
      seen = now == Level::kCritical ? Level::kWarning : now;  // recovering, not yet well
    }
    if (seen != thruster_pending_[k]) {
      thruster_pending_[k] = seen;
      thruster_bad_since_ns_[k] = now_ns;
    }
    if (seen == now || seconds(now_ns - thruster_bad_since_ns_[k]) < t_.thruster_hold_s) continue;
    char code[32];
    std::snprintf(code, sizeof code, "thruster_%d", i);
    report(rule, seen, code,
           seen == Level::kCritical ? "thruster %d delivers no thrust (%.0f %% of %.0f N asked): "
                                      "disable it in the thruster panel so the others re-plan"
           : seen == Level::kWarning
               ? "thruster %d delivers only %.0f %% of the %.0f N asked: a fouled or damaged "
                 "propeller; disable it or fly gently"
               : "thruster %d delivers what it is asked again (%.0f %% of %.0f N)",
           i, 100 * fraction, std::abs(cmd));
  }
}

}  // namespace scorpion::vehicle::safety
