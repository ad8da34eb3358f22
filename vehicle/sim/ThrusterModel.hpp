#pragma once

#include <system_error>
#include <vector>

#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/allocation/T200Table.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"

namespace scorpion::vehicle::sim {

struct ThrusterModelConfig {
  double time_constant_s = 0.15;  // first-order lag (docs/reference.md, Hydrodynamics)
  // The four 48->12 V converters in parallel, seen as a 12 V source behind 0.02 ohm: about
  // 1.4 V of sag at the 70 A of a hard manoeuvre, 2.7 V if all eight ran flat out.
  double supply_voltage_v = 12.0;
  double source_resistance_ohm = 0.02;

  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

// Commanded thrust -> delivered thrust for each T200 (hull-thrust terms: positive pushes
// along the thruster's axis), and the bus they load:
//  - dead band: a command weaker than the weakest thrust the table shows gives 0;
//  - clipped to the T200 forward/reverse limits at the present bus voltage (a reversed
//    thruster swaps them; a disabled one gives 0);
//  - first-order lag towards the clipped command;
//  - bus current from the T200 current table, bus voltage = supply - R * current.
// The T200 data (Blue Robotics, Sept 2019) is sampled at 10, 11, ..., 20 V at start-up and
// interpolated linearly in between; below 10 V the 10 V figures are used.
class ThrusterModel {
 public:
  // Throws std::invalid_argument when the layout or the configuration is unusable.
  ThrusterModel(const allocation::ThrusterLayout& layout, const ThrusterModelConfig& config);

  [[nodiscard]] int size() const { return static_cast<int>(thrusters_.size()); }
  // Returns std::errc::invalid_argument (and goes neutral) on a size mismatch or a
  // non-finite command.
  std::error_code set_commands(const allocation::ThrustVector& commanded_n);
  void set_neutral();
  // A thruster that dies (flooded motor, cut wire) delivers 0 whatever it is told, and draws
  // no current, until it is repaired. False when i is not a thruster of this layout.
  bool set_failed(int i, bool dead);
  [[nodiscard]] bool failed(int i) const;
  // A damaged propeller: thruster i delivers this fraction (0-1) of what it would. False when
  // i is not a thruster or the fraction is outside 0-1.
  bool set_efficiency(int i, double fraction);
  [[nodiscard]] double efficiency(int i) const;
  // The supply failing: its voltage drops by sag_v (0-6 V); an extra load on the bus (a short,
  // water on a connector) draws extra_a (0-200 A) beside the thrusters. False outside those.
  bool set_supply_sag_v(double sag_v);
  bool set_extra_load_a(double extra_a);
  [[nodiscard]] const allocation::ThrustVector& commanded() const { return commanded_; }

  // Advances the lag and the bus by dt seconds.
  void step(double dt);

  [[nodiscard]] const allocation::ThrustVector& delivered() const { return delivered_; }
  [[nodiscard]] double bus_voltage_v() const { return bus_voltage_v_; }
  [[nodiscard]] double bus_current_a() const { return bus_current_a_; }
  // Limits of thruster i at the present bus voltage, as positive numbers in hull-thrust
  // terms (0 when disabled).
  [[nodiscard]] double positive_limit_n(int i) const;
  [[nodiscard]] double negative_limit_n(int i) const;
  // Current thruster i would draw delivering hull thrust f at bus voltage v.
  [[nodiscard]] double current_a(int i, double f, double v) const;

 private:
  struct Mounting {
    bool reversed;
    bool enabled;
    bool failed;            // the hardware died at run time (scenarios): it delivers nothing
    double efficiency = 1;  // fraction of the thrust it delivers (a damaged propeller)
    [[nodiscard]] bool running() const { return enabled && !failed; }
  };
  // The T200 at one voltage, with its limits precomputed: the hot path only interpolates.
  struct Sample {
    allocation::T200Table table;
    double max_forward_n;
    double max_reverse_n;
    double dead_forward_n;  // the weakest non-zero forward thrust in the table
    double dead_reverse_n;
  };
  struct Bracket {
    const Sample* lo;
    const Sample* hi;
    double w;  // weight of hi
  };

  [[nodiscard]] Bracket bracket(double volts) const;
  // Propeller thrust (positive = the T200's forward direction) after dead band and limits.
  [[nodiscard]] static double shape(double prop_n, const Bracket& b);

  std::vector<Mounting> thrusters_;
  std::vector<Sample> samples_;
  ThrusterModelConfig config_;
  allocation::ThrustVector commanded_;
  allocation::ThrustVector delivered_;
  double bus_voltage_v_;
  double bus_current_a_ = 0;
  double supply_sag_v_ = 0;
  double extra_load_a_ = 0;
};

}  // namespace scorpion::vehicle::sim
