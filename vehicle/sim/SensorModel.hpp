#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <random>

#include <Eigen/Core>

#include "vehicle/core/VehicleState.hpp"
#include "vehicle/sim/RigidBodySim.hpp"

namespace scorpion::vehicle::sim {

inline constexpr double kRadPerDeg = std::numbers::pi / 180;

// Noise figures of the simulated sensors; angles in rad, rates in Hz, SI elsewhere. The named
// profiles (SensorProfiles.hpp) fill this in; docs/architecture.md has the table.
struct SensorConfig {
  std::uint64_t seed = 1;
  // Bar02 (MS5837-02BA): a 2 bar sensor, so it saturates at about 10 m of water.
  double depth_rate_hz = 25;
  double depth_sigma_m = 0.002;
  double depth_max_m = 10.0;
  // Gyro: white noise plus a slow, bounded bias wander (first-order Gauss-Markov).
  double gyro_rate_hz = 400;
  double gyro_sigma_rad_s = 0.3 * kRadPerDeg;
  double gyro_bias_sigma_rad_s = 0.05 * kRadPerDeg;
  double gyro_bias_time_s = 300;
  // Attitude (the AHRS's output), sample-and-hold at its rate.
  double attitude_rate_hz = 50;
  double roll_pitch_sigma_rad = 0.2 * kRadPerDeg;
  double yaw_sigma_rad = 0.5 * kRadPerDeg;
  // DVL: velocity over ground in the body frame, with a scale error, delivered late.
  bool dvl = true;
  double dvl_rate_hz = 8;
  double dvl_sigma_m_s = 0.005;
  double dvl_scale_error = 0.01;  // measured = (1 + e) * true + noise
  double dvl_latency_s = 0.1;
  // USBL: a position fix in NED, delivered late, with a fixed bias and occasional outliers
  // (multipath), which come with outlier_sigma instead of sigma.
  bool usbl = false;
  double usbl_rate_hz = 2;
  double usbl_sigma_m = 0.1;
  double usbl_latency_s = 0.5;
  double usbl_outlier_probability = 0.01;
  double usbl_outlier_sigma_m = 3.0;
  Eigen::Vector3d usbl_bias_ned = Eigen::Vector3d::Zero();
  // The down-looking camera's visual odometry (the camera itself is attached to the simulator
  // as a SeabedCameraSensor: the renderer is not part of the physics).
  bool visual = false;
  // BMP388 in the sealed electronics tube.
  double internal_pressure_pa = 101000;
  double internal_pressure_sigma_pa = 2;
  double internal_temperature_c = 25;
  double internal_temperature_sigma_c = 0.01;
  // A humidity sensor beside it (dry air sealed in at assembly).
  double internal_humidity_pct = 35;
  double internal_humidity_sigma_pct = 0.1;

  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

// Turns the true body state into what the sensors would report, sample-and-hold at each
// sensor's own rate, each measurement stamped with the time it was taken; the DVL and the
// USBL hand theirs over only after their latency. No sensor reports the true position.
// Deterministic for a seed and a sequence of sample() calls: one std::mt19937_64 per model.
class SensorModel {
 public:
  explicit SensorModel(const SensorConfig& config);

  // Fills the measured fields of out (attitude, rates, depth, DVL, USBL, internal
  // pressure/temperature, leak) for time t_ns. position_ned/velocity_body are left alone.
  void sample(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out);

  void set_leak(bool leak) { leak_ = leak; }
  [[nodiscard]] bool leak() const { return leak_; }
  // A sensor that fails (or loses bottom lock) reports invalid from the next sample on.
  void set_dvl_working(bool working);
  void set_usbl_working(bool working);
  void set_usbl_bias_ned(const Eigen::Vector3d& bias) { config_.usbl_bias_ned = bias; }
  [[nodiscard]] bool dvl_working() const { return config_.dvl && dvl_working_; }
  [[nodiscard]] bool usbl_working() const { return config_.usbl && usbl_working_; }
  [[nodiscard]] const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  [[nodiscard]] const SensorConfig& config() const { return config_; }

 private:
  // A measurement taken at t_meas_ns that the vehicle receives at t_ready_ns.
  struct InFlight {
    std::int64_t t_meas_ns = 0;
    std::int64_t t_ready_ns = 0;
    Eigen::Vector3d value = Eigen::Vector3d::Zero();
  };
  // A few measurements in flight at once (latency over period is at most 1 here); fixed
  // size so that sampling never allocates.
  struct Pipe {
    std::array<InFlight, 8> slots{};
    int head = 0;
    int count = 0;
    void push(const InFlight& m);
    // The newest measurement ready at t, if any (older ready ones are superseded).
    bool pop_ready(std::int64_t t, InFlight& out);
    void clear() { head = count = 0; }
  };

  double noise(double sigma) { return sigma * normal_(rng_); }
  double uniform() { return uniform_(rng_); }
  // True when a sensor running at rate_hz takes a new sample at t_ns; schedules the next one.
  static bool due(std::int64_t t_ns, double rate_hz, std::int64_t& next_ns);
  void update_gyro_bias(std::int64_t t_ns);
  void sample_dvl(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out);
  void sample_usbl(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out);

  SensorConfig config_;
  std::mt19937_64 rng_;
  // The humidity sensor has a generator of its own, so adding it left every other sensor's
  // noise sequence (and every seeded run) as it was.
  std::mt19937_64 humidity_rng_;
  std::normal_distribution<double> humidity_normal_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  bool started_ = false;
  std::int64_t last_t_ns_ = 0;
  std::int64_t next_depth_ns_ = 0;
  std::int64_t next_gyro_ns_ = 0;
  std::int64_t next_attitude_ns_ = 0;
  std::int64_t next_dvl_ns_ = 0;
  std::int64_t next_usbl_ns_ = 0;
  double depth_m_ = 0;
  std::array<double, 3> rates_{};
  std::array<double, 4> attitude_wxyz_{1, 0, 0, 0};
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Pipe dvl_pipe_;
  Pipe usbl_pipe_;
  InFlight dvl_last_{};
  InFlight usbl_last_{};
  bool dvl_have_ = false;
  bool usbl_have_ = false;
  bool dvl_working_ = true;
  bool usbl_working_ = true;
  bool leak_ = false;
};

}  // namespace scorpion::vehicle::sim
