#pragma once

#include <cstdint>
#include <random>

#include "vehicle/core/VehicleState.hpp"
#include "vehicle/sensors/LeakDebouncer.hpp"
#include "vehicle/sim/faults/FaultSet.hpp"

namespace scorpion::vehicle::sim::faults {

// How the faulty vehicle's sensors differ from the healthy ones: applied to each sample after
// the sensor model, so a fault shows only in what the sensors report (the control loop and the
// supervisor must notice it the way they would on the real vehicle). Deterministic for a seed.
//  - leak: the tube's pressure climbs at the set rate (capped), the humidity rises towards
//    100 % (time constant 20 s), and the probe at the bottom of the tube reads wet after the
//    fault's probe_delay_s; the probe goes through the real LeakDebouncer (200 ms wet, 2 s dry);
//  - depth frozen: the reading at injection, held; depth noisy: extra Gaussian noise;
//  - IMU drift: the AHRS heading walks off at the set rate, the gyro rates stay right;
//  - DVL / USBL dropout: no fixes;
//  - hull heating: the temperature climbs at the set rate (capped at +80 C) and the sealed
//    gas's pressure with it (p proportional to T).
// Thrusters and the bus are the backend's (ThrusterModel), not this class's.
class FaultEffects {
 public:
  static constexpr double kMaxLeakRisePa = 60'000;
  static constexpr double kMaxHeatingC = 80;

  explicit FaultEffects(std::uint64_t seed);

  void apply(const FaultSet& faults, std::int64_t t_ns, core::VehicleState& s);
  // The probe's raw (undebounced) reading of the last apply().
  [[nodiscard]] bool probe_wet() const { return probe_wet_; }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  sensors::LeakDebouncer probe_;
  bool probe_wet_ = false;
  bool frozen_have_ = false;
  double frozen_depth_m_ = 0;
  double humidity_extra_pct_ = 0;
  std::int64_t last_t_ns_ = 0;
};

}  // namespace scorpion::vehicle::sim::faults
