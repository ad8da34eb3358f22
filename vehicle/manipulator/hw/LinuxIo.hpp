#pragma once

#include <string>
#include <system_error>

namespace scorpion::vehicle::manipulator::hw {

// The three kinds of line a BTS7960 needs, as interfaces so the driver runs against the
// kernel's sysfs/gpiod files on the Pi and against a fake tree in tests.
class PwmOutput {
 public:
  virtual ~PwmOutput() = default;
  // Fraction of the period, 0..1.
  [[nodiscard]] virtual std::error_code set_duty(double fraction) = 0;
  [[nodiscard]] virtual std::string describe() const = 0;
};

class DigitalOutput {
 public:
  virtual ~DigitalOutput() = default;
  [[nodiscard]] virtual std::error_code set(bool high) = 0;
  [[nodiscard]] virtual std::string describe() const = 0;
};

class AnalogInput {
 public:
  virtual ~AnalogInput() = default;
  // Volts at the pin.
  [[nodiscard]] virtual std::error_code read_volts(double& v) = 0;
  [[nodiscard]] virtual std::string describe() const = 0;
};

}  // namespace scorpion::vehicle::manipulator::hw
