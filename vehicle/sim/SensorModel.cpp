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
  auto rate = [&](const std::string& field, double v) {
    check(v > 0 && v <= 1000, field, v, "0 to 1000 Hz");
  };
  auto latency = [&](const std::string& field, double v) {
    check(std::isfinite(v) && v >= 0 && v <= 2, field, v, "0 to 2 s");
  };
  rate("depth_rate_hz", depth_rate_hz);
  rate("gyro_rate_hz", gyro_rate_hz);
  rate("attitude_rate_hz", attitude_rate_hz);
  rate("dvl_rate_hz", dvl_rate_hz);
  rate("usbl_rate_hz", usbl_rate_hz);
  check(depth_max_m > 0 && depth_max_m <= 1000, "depth_max_m", depth_max_m, "0 to 1000 m");
  check(gyro_bias_time_s > 0 && std::isfinite(gyro_bias_time_s), "gyro_bias_time_s",
        gyro_bias_time_s, "> 0 s");
  sigma("depth_sigma_m", depth_sigma_m);
  sigma("gyro_sigma_rad_s", gyro_sigma_rad_s);
  sigma("gyro_bias_sigma_rad_s", gyro_bias_sigma_rad_s);
  sigma("roll_pitch_sigma_rad", roll_pitch_sigma_rad);
  sigma("yaw_sigma_rad", yaw_sigma_rad);
  sigma("dvl_sigma_m_s", dvl_sigma_m_s);
  sigma("usbl_sigma_m", usbl_sigma_m);
  sigma("usbl_outlier_sigma_m", usbl_outlier_sigma_m);
  sigma("internal_pressure_sigma_pa", internal_pressure_sigma_pa);
  sigma("internal_temperature_sigma_c", internal_temperature_sigma_c);
  sigma("internal_humidity_sigma_pct", internal_humidity_sigma_pct);
  check(internal_humidity_pct >= 0 && internal_humidity_pct <= 100, "internal_humidity_pct",
        internal_humidity_pct, "0 to 100 %");
  check(std::isfinite(dvl_scale_error) && std::abs(dvl_scale_error) <= 0.2, "dvl_scale_error",
        dvl_scale_error, "-0.2 to 0.2");
  latency("dvl_latency_s", dvl_latency_s);
  latency("usbl_latency_s", usbl_latency_s);
  // The in-flight pipes hold 8 measurements.
  check(dvl_latency_s * dvl_rate_hz < 7, "dvl_latency_s", dvl_latency_s, "under 7 DVL periods");
  check(usbl_latency_s * usbl_rate_hz < 7, "usbl_latency_s", usbl_latency_s,
        "under 7 USBL periods");
  check(usbl_outlier_probability >= 0 && usbl_outlier_probability <= 1, "usbl_outlier_probability",
        usbl_outlier_probability, "0 to 1");
  for (int i = 0; i < 3; ++i) {
    check(std::isfinite(usbl_bias_ned[i]) && std::abs(usbl_bias_ned[i]) <= 10,
          "usbl_bias_ned[" + std::to_string(i) + "]", usbl_bias_ned[i], "-10 to 10 m");
  }
  check(std::isfinite(internal_pressure_pa) && internal_pressure_pa > 0, "internal_pressure_pa",
        internal_pressure_pa, "> 0 Pa");
  check(std::isfinite(internal_temperature_c), "internal_temperature_c", internal_temperature_c,
        "finite");
}

void SensorModel::Pipe::push(const InFlight& m) {
  const int cap = static_cast<int>(slots.size());
  if (count == cap) {  // full: the oldest is lost, as a saturated link would lose it
    head = (head + 1) % cap;
    --count;
  }
  slots[static_cast<std::size_t>((head + count) % cap)] = m;
  ++count;
}

bool SensorModel::Pipe::pop_ready(std::int64_t t, InFlight& out) {
  bool any = false;
  const int cap = static_cast<int>(slots.size());
  while (count > 0 && slots[static_cast<std::size_t>(head)].t_ready_ns <= t) {
    out = slots[static_cast<std::size_t>(head)];
    head = (head + 1) % cap;
    --count;
    any = true;
  }
  return any;
}

SensorModel::SensorModel(const SensorConfig& config)
    : config_(config), rng_(config.seed), humidity_rng_(config.seed ^ 0x68756d6964ULL) {
  config_.validate();
}

void SensorModel::set_dvl_working(bool working) {
  dvl_working_ = working;
  if (!working) {
    dvl_pipe_.clear();
    dvl_have_ = false;
  }
}

void SensorModel::set_usbl_working(bool working) {
  usbl_working_ = working;
  if (!working) {
    usbl_pipe_.clear();
    usbl_have_ = false;
  }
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

void SensorModel::sample_dvl(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out) {
  if (dvl_working() && due(t_ns, config_.dvl_rate_hz, next_dvl_ns_)) {
    InFlight m;
    m.t_meas_ns = t_ns;
    m.t_ready_ns = t_ns + std::llround(config_.dvl_latency_s * 1e9);
    for (int i = 0; i < 3; ++i) {
      m.value[i] = (1 + config_.dvl_scale_error) * truth.nu[i] + noise(config_.dvl_sigma_m_s);
    }
    dvl_pipe_.push(m);
  }
  if (dvl_pipe_.pop_ready(t_ns, dvl_last_)) dvl_have_ = true;
  out.dvl_valid = dvl_working() && dvl_have_;
  out.dvl_t_mono_ns = out.dvl_valid ? dvl_last_.t_meas_ns : 0;
  for (int i = 0; i < 3; ++i) {
    out.dvl_velocity_body[static_cast<std::size_t>(i)] = out.dvl_valid ? dvl_last_.value[i] : 0.0;
  }
}

void SensorModel::sample_usbl(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out) {
  if (usbl_working() && due(t_ns, config_.usbl_rate_hz, next_usbl_ns_)) {
    InFlight m;
    m.t_meas_ns = t_ns;
    m.t_ready_ns = t_ns + std::llround(config_.usbl_latency_s * 1e9);
    const bool outlier = uniform() < config_.usbl_outlier_probability;
    const double sigma = outlier ? config_.usbl_outlier_sigma_m : config_.usbl_sigma_m;
    for (int i = 0; i < 3; ++i) {
      m.value[i] = truth.position_ned[i] + config_.usbl_bias_ned[i] + noise(sigma);
    }
    usbl_pipe_.push(m);
  }
  if (usbl_pipe_.pop_ready(t_ns, usbl_last_)) usbl_have_ = true;
  out.usbl_valid = usbl_working() && usbl_have_;
  out.usbl_t_mono_ns = out.usbl_valid ? usbl_last_.t_meas_ns : 0;
  for (int i = 0; i < 3; ++i) {
    out.usbl_position_ned[static_cast<std::size_t>(i)] = out.usbl_valid ? usbl_last_.value[i] : 0.0;
  }
}

void SensorModel::sample(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out) {
  if (!started_) {
    started_ = true;
    next_depth_ns_ = next_gyro_ns_ = next_attitude_ns_ = next_dvl_ns_ = next_usbl_ns_ = t_ns;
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
  if (due(t_ns, config_.attitude_rate_hz, next_attitude_ns_)) {
    const auto& q = truth.attitude;
    const auto e = core::euler_zyx_from_quaternion({q.w(), q.x(), q.y(), q.z()});
    const double roll = e[0] + noise(config_.roll_pitch_sigma_rad);
    const double pitch = e[1] + noise(config_.roll_pitch_sigma_rad);
    const double yaw = e[2] + noise(config_.yaw_sigma_rad);
    attitude_wxyz_ = core::quaternion_from_euler_zyx(roll, pitch, core::wrap_pi(yaw));
  }
  if (due(t_ns, config_.gyro_rate_hz, next_gyro_ns_)) {
    for (int i = 0; i < 3; ++i) {
      rates_[static_cast<std::size_t>(i)] =
          truth.nu[3 + i] + gyro_bias_[i] + noise(config_.gyro_sigma_rad_s);
    }
  }
  sample_dvl(t_ns, truth, out);
  sample_usbl(t_ns, truth, out);

  out.attitude_wxyz = attitude_wxyz_;
  out.rates_body = rates_;
  out.depth_m = depth_m_;
  out.internal_pressure_pa =
      config_.internal_pressure_pa + noise(config_.internal_pressure_sigma_pa);
  out.internal_temperature_c =
      config_.internal_temperature_c + noise(config_.internal_temperature_sigma_c);
  out.internal_humidity_pct =
      std::clamp(config_.internal_humidity_pct +
                     config_.internal_humidity_sigma_pct * humidity_normal_(humidity_rng_),
                 0.0, 100.0);
  out.leak = leak_;
}

}  // namespace scorpion::vehicle::sim
