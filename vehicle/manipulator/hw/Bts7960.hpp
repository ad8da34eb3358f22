#pragma once

#include <system_error>

#include "vehicle/manipulator/hw/LinuxIo.hpp"

namespace scorpion::vehicle::manipulator::hw {

// One BTS7960 H-bridge (the "IBT-2" module): RPWM drives forward, LPWM reverse, never both;
// R_EN and L_EN enable the half-bridges; the R_IS/L_IS current-sense pins (tied together on the
// module) give a voltage proportional to the load current through one ADC channel.
class Bts7960 {
 public:
  struct Lines {
    PwmOutput* forward = nullptr;          // RPWM
    PwmOutput* reverse = nullptr;          // LPWM
    DigitalOutput* enable = nullptr;       // R_EN and L_EN (one line, or wired together)
    AnalogInput* current_sense = nullptr;  // optional
  };
  // amps_per_volt: the module's sense ratio over its resistor (8500 / 1 kOhm ~ 8.5 A/V).
  Bts7960(Lines lines, double amps_per_volt = 8.5);

  // Duty in [-1, 1]: the inactive side is set to 0 before the active one rises, and enable
  // is raised only with a non-zero duty.
  [[nodiscard]] std::error_code drive(double duty);
  // Both sides 0 and the bridge disabled (the motor coasts): the failsafe.
  [[nodiscard]] std::error_code stop();
  [[nodiscard]] std::error_code read_current(double& amps);

 private:
  Lines lines_;
  double amps_per_volt_;
  bool enabled_ = false;
};

}  // namespace scorpion::vehicle::manipulator::hw
