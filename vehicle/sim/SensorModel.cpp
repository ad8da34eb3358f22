#include "vehicle/sim/SensorModel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vehicle/core/Euler.hpp"

namespace scorpion::vehicle::sim {

void SensorConfig::validate() const {
  auto check = [](bool ok, const std::string& field, double v, const std::string& allowed) {
    if (!ok) {
      throw std::invalid_argument("sensor model: " + field + " = " + std::to_string(v) +
                                  " is not allowed (" + allowed + ")");
    }
  };
  auto sigma = [&](const std::string& field, double v) {
    check(std::isfinite(v) && v >= 0, field, v, "a finite standard deviation >= 0");
  };
  check(depth_rate_hz > 0 && depth_rate_hz <= 1000, "depth_rate_hz", depth_rate_hz, "0 to 1000 Hz");
  check(dvl_rate_hz > 0 && dvl_rate_hz <= 1000, "dvl_rate_hz", dvl_rate_hz, "0 to 1000 Hz");
  check(depth_max_m > 0 && depth_max_m <= 1000, "depth_max_m", depth_max_m, "0 to 1000 m");
  check(gyro_bias_time_s > 0 && std::isfinite(gyro_bias_time_s), "gyro_bias_time_s",
        gyro_bias_time_s, "> 0 s");
  sigma("depth_sigma_m", depth_sigma_m);
  sigma("gyro_sigma_rad_s", gyro_sigma_rad_s);
  sigma("gyro_bias_sigma_rad_s", gyro_bias_sigma_rad_s);
  sigma("roll_pitch_sigma_rad", roll_pitch_sigma_rad);
  sigma("yaw_sigma_rad", yaw_sigma_rad);
  sigma("dvl_sigma_m_s", dvl_sigma_m_s);
  sigma("position_sigma_m", position_sigma_m);
  sigma("internal_pressure_sigma_pa", internal_pressure_sigma_pa);
  sigma("internal_temperature_sigma_c", internal_temperature_sigma_c);
  check(std::isfinite(internal_pressure_pa) && internal_pressure_pa > 0, "internal_pressure_pa",
        internal_pressure_pa, "> 0 Pa");
  check(std::isfinite(internal_temperature_c), "internal_temperature_c", internal_temperature_c,
        "finite");
}

SensorModel::SensorModel(const SensorConfig& config) : config_(config), rng_(config.seed) {
  config_.validate();
}

bool SensorModel::due(std::int64_t t_ns, double rate_hz, std::int64_t& next_ns) {
  if (t_ns < next_ns) return false;
  const auto period = static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
  next_ns += period;
  // After a long gap, resume the schedule from now instead of catching up.
  if (next_ns <= t_ns) next_ns = t_ns + period;
  return true;
}

void SensorModel::update_gyro_bias(std::int64_t t_ns) {
  const double dt = static_cast<double>(t_ns - last_t_ns_) * 1e-9;
  if (dt <= 0) return;
  // Exact discretisation of db/dt = -b/T + w, stationary standard deviation sigma_b.
  const double a = std::exp(-dt / config_.gyro_bias_time_s);
  const double s = config_.gyro_bias_sigma_rad_s * std::sqrt(1 - a * a);
  for (int i = 0; i < 3; ++i) gyro_bias_[i] = a * gyro_bias_[i] + noise(s);
}

void SensorModel::sample(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out) {
  if (!started_) {
    started_ = true;
    next_depth_ns_ = t_ns;
    next_dvl_ns_ = t_ns;
    // Start the bias from its stationary distribution, not from a suspiciously perfect zero.
    for (int i = 0; i < 3; ++i) gyro_bias_[i] = noise(config_.gyro_bias_sigma_rad_s);
  } else {
    update_gyro_bias(t_ns);
  }
  last_t_ns_ = std::max(last_t_ns_, t_ns);

  if (due(t_ns, config_.depth_rate_hz, next_depth_ns_)) {
    // Out of the water the sensor reads atmospheric pressure, i.e. zero depth.
    const double d = std::max(truth.position_ned.z(), 0.0) + noise(config_.depth_sigma_m);
    depth_m_ = std::min(d, config_.depth_max_m);
  }
  if (config_.position_source && due(t_ns, config_.dvl_rate_hz, next_dvl_ns_)) {
    for (int i = 0; i < 3; ++i) {
      velocity_body_[i] = truth.nu[i] + noise(config_.dvl_sigma_m_s);
      position_ned_[i] = truth.position_ned[i] + noise(config_.position_sigma_m);
    }
  }

  const auto& q = truth.attitude;
  const auto e = core::euler_zyx_from_quaternion({q.w(), q.x(), q.y(), q.z()});
  const double roll = e[0] + noise(config_.roll_pitch_sigma_rad);
  const double pitch = e[1] + noise(config_.roll_pitch_sigma_rad);
  const double yaw = e[2] + noise(config_.yaw_sigma_rad);
  out.attitude_wxyz = core::quaternion_from_euler_zyx(roll, pitch, core::wrap_pi(yaw));
  for (int i = 0; i < 3; ++i) {
    out.rates_body[static_cast<std::size_t>(i)] =
        truth.nu[3 + i] + gyro_bias_[i] + noise(config_.gyro_sigma_rad_s);
  }

  out.depth_m = depth_m_;
  out.position_valid = config_.position_source;
  out.velocity_valid = config_.position_source;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.position_ned[k] = config_.position_source ? position_ned_[i] : 0.0;
    out.velocity_body[k] = config_.position_source ? velocity_body_[i] : 0.0;
  }
  out.internal_pressure_pa =
      config_.internal_pressure_pa + noise(config_.internal_pressure_sigma_pa);
  out.internal_temperature_c =
      config_.internal_temperature_c + noise(config_.internal_temperature_sigma_c);
  out.leak = leak_;
}

}  // namespace scorpion::vehicle::sim
