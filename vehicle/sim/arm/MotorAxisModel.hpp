#pragma once

#include <optional>

#include "vehicle/manipulator/AxisSpec.hpp"

namespace scorpion::vehicle::sim::arm {

// A 12 V brushed DC motor behind a gearbox (and, for a gripper, a lead screw), as the BTS7960
// drives it: duty -> armature voltage; current from the back-EMF; torque against viscous and
// Coulomb friction; a stall at the soft limits' hard stops and, for a gripper, at an object
// between the jaws, where the current (and so the jaw force) rises to what the voltage allows.
struct MotorParams {
  double bus_v = 12.0;
  double resistance_ohm = 2.4;     // stall current 5 A at 12 V
  double torque_constant = 0.018;  // N m / A (= back-EMF V s / rad)
  double rotor_inertia = 2e-6;     // kg m^2 at the motor
  double viscous = 2e-6;           // N m s / rad at the motor
  double coulomb_nm = 0.002;       // N m at the motor
  double no_load_current_a = 0.15;
  double efficiency = 0.3;  // through gearbox and (gripper) lead screw
  double lead_m = 0.002;    // gripper: jaw travel per output turn
};

class MotorAxisModel {
 public:
  // The gearbox is chosen so that full duty runs the output at 1.15x the axis' max speed
  // (the controller drives speed open-loop through the duty).
  MotorAxisModel(const manipulator::AxisSpec& spec, MotorParams p = {});

  void step(double duty, double dt_s);
  // An object of this width between the jaws (gripper only); nullopt removes it.
  void set_object(std::optional<double> width_m) { object_m_ = width_m; }

  [[nodiscard]] double position() const { return position_; }  // unbounded
  [[nodiscard]] double current_a() const { return current_a_; }
  // Gripper: force on the object (N), 0 without contact.
  [[nodiscard]] double jaw_force_n() const { return jaw_force_n_; }
  [[nodiscard]] double output_velocity() const;
  void set_position(double p) { position_ = p; }

 private:
  [[nodiscard]] double output_per_motor_rad() const;
  [[nodiscard]] std::optional<double> stop_ahead(double direction) const;

  manipulator::AxisSpec spec_;
  MotorParams p_;
  double gear_ = 1;
  double omega_ = 0;  // motor, rad/s
  double position_ = 0;
  double current_a_ = 0;
  double jaw_force_n_ = 0;
  std::optional<double> object_m_;
};

}  // namespace scorpion::vehicle::sim::arm
