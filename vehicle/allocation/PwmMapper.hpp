#pragma once

#include <array>

#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/allocation/T200Table.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"

namespace scorpion::vehicle::allocation {

struct PwmMapperConfig {
  // ESC command resolution in us; 0 sends the exact (fractional) PWM.
  double quantum_us = 1.0;
  // A running thruster stops only below this fraction of its start thrust, so a demand that
  // hovers at the dead-band edge does not start and stop the motor every cycle.
  double release_fraction = 0.5;
};

// Hull thrust -> ESC PWM for each thruster, through the T200 table's monotone inverse.
// A stopped thruster starts when the demand reaches the smallest thrust measured outside the
// dead band (about 0.4 N at 12 V); a running one stops below release_fraction of that.
// Reversed propellers get the mirrored PWM (their hull force is minus the table's thrust).
class PwmMapper {
 public:
  struct Output {
    double pwm_us = 1500;
    double thrust_n = 0;  // what the thruster delivers at pwm_us (hull force along its axis)
    double current_a = 0;
  };

  // Throws std::invalid_argument naming the field when the layout or config is unusable.
  PwmMapper(T200Table table, const ThrusterLayout& layout, PwmMapperConfig config = {});

  [[nodiscard]] int size() const { return count_; }
  [[nodiscard]] bool reversed(int i) const { return reversed_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] bool running(int i) const { return running_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] const T200Table& table() const { return table_; }
  [[nodiscard]] const PwmMapperConfig& config() const { return config_; }
  // Smallest hull thrust magnitude that starts thruster i in the direction of sign(thrust_n).
  [[nodiscard]] double start_thrust_n(int i, double thrust_n) const;

  // One cycle's command for thruster i, with the start/stop hysteresis (updates its state).
  Output map(int i, double thrust_n);
  // The command a running thruster gets (no start/stop decision); map never draws more current.
  [[nodiscard]] Output map_running(int i, double thrust_n) const;
  // map_running(i, thrust_n).current_a without the rest.
  [[nodiscard]] double running_current_a(int i, double thrust_n) const;
  // Every thruster stopped.
  void reset() { running_.fill(false); }

 private:
  [[nodiscard]] double command_pwm(int i, double thrust_n) const;

  T200Table table_;
  PwmMapperConfig config_;
  int count_ = 0;
  std::array<bool, core::kMaxThrusters> reversed_{};
  std::array<bool, core::kMaxThrusters> running_{};
  double start_forward_n_ = 0;  // table thrust at the first measured point past each edge
  double start_reverse_n_ = 0;
};

}  // namespace scorpion::vehicle::allocation
