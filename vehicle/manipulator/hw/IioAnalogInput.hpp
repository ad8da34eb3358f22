#pragma once

#include <string>

#include "vehicle/manipulator/hw/LinuxIo.hpp"

namespace scorpion::vehicle::manipulator::hw {

// An ADC channel through the kernel's IIO sysfs interface (an ADS1115 on the Pi's I2C, say):
// volts = in_voltageN_raw * in_voltageN_scale (or the device-wide in_voltage_scale) / 1000.
class IioAnalogInput final : public AnalogInput {
 public:
  IioAnalogInput(std::string device_dir, int channel);
  [[nodiscard]] std::error_code read_volts(double& v) override;
  [[nodiscard]] std::string describe() const override;

 private:
  std::string dir_;
  int channel_;
};

}  // namespace scorpion::vehicle::manipulator::hw
