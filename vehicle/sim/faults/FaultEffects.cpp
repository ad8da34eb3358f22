#include "vehicle/sim/faults/FaultEffects.hpp"

#include <algorithm>
#include <cmath>

#include "vehicle/core/Euler.hpp"

namespace scorpion::vehicle::sim::faults {

namespace {
constexpr double kKelvin = 273.15;
constexpr double kHumidityTimeS = 20;
constexpr double kRadPerDeg = 3.14159265358979323846 / 180;
double seconds(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}
}  // namespace

FaultEffects::FaultEffects(std::uint64_t seed)
    : rng_(seed ^ 0x9e3779b97f4a7c15ULL), probe_(200'000'000, 2'000'000'000) {}

void FaultEffects::apply(const FaultSet& faults, std::int64_t t_ns, core::VehicleState& s) {
  const double dt = last_t_ns_ == 0 ? 0.0 : std::max(0.0, seconds(t_ns - last_t_ns_));
  last_t_ns_ = t_ns;
  using K = FaultKind;

  // Heating first: the gas law then scales the tube's pressure, leak or not.
  if (faults.active(K::kHullHeating)) {
    const auto& e = faults.get(K::kHullHeating);
    const double rise = std::min(kMaxHeatingC, e.params[0] / 60 * seconds(t_ns - e.since_mono_ns));
    const double t0 = s.internal_temperature_c;
    s.internal_temperature_c = t0 + rise;
    s.internal_pressure_pa *= (s.internal_temperature_c + kKelvin) / (t0 + kKelvin);
  }

  const bool leaking = faults.active(K::kLeak);
  if (leaking) {
    const auto& e = faults.get(K::kLeak);
    const double for_s = seconds(t_ns - e.since_mono_ns);
    s.internal_pressure_pa += std::min(kMaxLeakRisePa, e.params[0] * for_s);
    const double room = s.internal_humidity_pct >= 0 ? 100 - s.internal_humidity_pct : 0;
    humidity_extra_pct_ += (room - humidity_extra_pct_) * (1 - std::exp(-dt / kHumidityTimeS));
    // The water reaches the probe at the bottom of the tube after probe_delay_s.
    probe_wet_ = seconds(t_ns - e.since_mono_ns) >= e.params[1];
  } else {
    humidity_extra_pct_ = 0;
    probe_wet_ = false;
  }
  if (s.internal_humidity_pct >= 0) {
    s.internal_humidity_pct = std::min(100.0, s.internal_humidity_pct + humidity_extra_pct_);
  }
  // The probe's debouncer runs on every sample, so a leak that stops dries out like the real one.
  s.leak = probe_.update(probe_wet_, t_ns) || s.leak;

  if (faults.active(K::kDepthFrozen)) {
    if (!frozen_have_) {
      frozen_have_ = true;
      frozen_depth_m_ = s.depth_m;
    }
    s.depth_m = frozen_depth_m_;
  } else {
    frozen_have_ = false;
  }
  if (faults.active(K::kDepthNoisy)) {
    s.depth_m = std::max(0.0, s.depth_m + faults.param(K::kDepthNoisy, 0) * normal_(rng_));
  }

  if (faults.active(K::kImuDrift)) {
    const auto& e = faults.get(K::kImuDrift);
    const double drift = e.params[0] / 60 * kRadPerDeg * seconds(t_ns - e.since_mono_ns);
    const auto rpy = core::euler_zyx_from_quaternion(s.attitude_wxyz);
    s.attitude_wxyz =
        core::quaternion_from_euler_zyx(rpy[0], rpy[1], core::wrap_pi(rpy[2] + drift));
  }

  if (faults.active(K::kDvlDropout)) {
    s.dvl_valid = false;
    s.dvl_velocity_body = {};
    s.dvl_t_mono_ns = 0;
  }
  if (faults.active(K::kUsblDropout)) {
    s.usbl_valid = false;
    s.usbl_position_ned = {};
    s.usbl_t_mono_ns = 0;
  }
}

}  // namespace scorpion::vehicle::sim::faults
