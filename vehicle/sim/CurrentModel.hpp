#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace scorpion::vehicle::sim {

struct CurrentConfig {
  Eigen::Vector3d steady_ned = Eigen::Vector3d::Zero();  // m/s
  // Gusts: first-order Gauss-Markov per horizontal axis, clipped (0 sigma = no gusts).
  double gust_sigma_m_s = 0;
  double gust_time_s = 5;
  double gust_clip_m_s = 0.1;
  std::uint64_t seed = 1;

  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

// The water current the hull sees: a steady part plus gusts on north and east. The gusts are
// advanced on the physics step with the exact discretisation of db/dt = -b/T + w, so their
// statistics do not depend on the step, and one std::mt19937_64 makes them repeatable.
class CurrentModel {
 public:
  explicit CurrentModel(const CurrentConfig& config);

  void step(double dt);
  [[nodiscard]] Eigen::Vector3d current_ned() const;
  [[nodiscard]] const Eigen::Vector2d& gust_ne() const { return gust_; }
  [[nodiscard]] const CurrentConfig& config() const { return config_; }
  // Changes the steady part (scenario events); the gust state carries on.
  void set_steady_ned(const Eigen::Vector3d& c) { config_.steady_ned = c; }
  // Changes the gust statistics; the present gust is clipped to the new limit.
  void set_gusts(double sigma_m_s, double time_s, double clip_m_s);

 private:
  CurrentConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector2d gust_ = Eigen::Vector2d::Zero();
  // Per-step coefficients, recomputed only when dt changes.
  double last_dt_ = -1;
  double a_ = 0;
  double s_ = 0;
};

}  // namespace scorpion::vehicle::sim
