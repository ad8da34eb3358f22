#pragma once

#include <cstdint>
#include <numbers>
#include <random>

#include <Eigen/Core>

#include "vehicle/core/VehicleState.hpp"
#include "vehicle/sim/RigidBodySim.hpp"

namespace scorpion::vehicle::sim {

inline constexpr double kRadPerDeg = std::numbers::pi / 180;

// Noise figures of the simulated sensors; angles in rad, rates in Hz, SI elsewhere.
struct SensorConfig {
  std::uint64_t seed = 1;
  // Bar02 (MS5837-02BA): a 2 bar sensor, so it saturates at about 10 m of water.
  double depth_rate_hz = 25;
  double depth_sigma_m = 0.002;
  double depth_max_m = 10.0;
  // Gyro: white noise plus a slow, bounded bias wander (first-order Gauss-Markov).
  double gyro_sigma_rad_s = 0.3 * kRadPerDeg;
  double gyro_bias_sigma_rad_s = 0.05 * kRadPerDeg;
  double gyro_bias_time_s = 300;
  double roll_pitch_sigma_rad = 0.2 * kRadPerDeg;
  double yaw_sigma_rad = 0.5 * kRadPerDeg;
  // Position source: DVL-like velocity over ground, and, for now, simulator ground truth
  // with noise as the position (no dead reckoning yet). Off: both are reported invalid.
  bool position_source = true;
  double dvl_rate_hz = 8;
  double dvl_sigma_m_s = 0.005;
  double position_sigma_m = 0.01;
  // BMP388 in the sealed electronics tube.
  double internal_pressure_pa = 101000;
  double internal_pressure_sigma_pa = 2;
  double internal_temperature_c = 25;
  double internal_temperature_sigma_c = 0.01;

  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

// Turns the true body state into what the sensors would report, sample-and-hold at each
// sensor's own rate. Deterministic for a seed and a sequence of sample() calls: one
// std::mt19937_64 per model, no global RNG.
class SensorModel {
 public:
  explicit SensorModel(const SensorConfig& config);

  // Fills the measured fields of out (position, attitude, velocity, rates, depth,
  // internal pressure/temperature, leak) for time t_ns.
  void sample(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out);

  void set_leak(bool leak) { leak_ = leak; }
  [[nodiscard]] bool leak() const { return leak_; }
  [[nodiscard]] const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  [[nodiscard]] const SensorConfig& config() const { return config_; }

 private:
  double noise(double sigma) { return sigma * normal_(rng_); }
  // True when a sensor running at rate_hz takes a new sample at t_ns; schedules the next one.
  static bool due(std::int64_t t_ns, double rate_hz, std::int64_t& next_ns);
  void update_gyro_bias(std::int64_t t_ns);

  SensorConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool started_ = false;
  std::int64_t last_t_ns_ = 0;
  std::int64_t next_depth_ns_ = 0;
  std::int64_t next_dvl_ns_ = 0;
  double depth_m_ = 0;
  Eigen::Vector3d velocity_body_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_ned_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  bool leak_ = false;
};

}  // namespace scorpion::vehicle::sim
