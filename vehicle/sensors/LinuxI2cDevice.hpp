#pragma once

#include <cstdint>
#include <string>

#include "vehicle/sensors/I2cDevice.hpp"

namespace scorpion::vehicle::sensors {

// A device on a Linux I2C bus (/dev/i2c-N through the i2c-dev driver). Opening fails with the
// system's error (no such bus, permission) and the caller names the device in its message.
class LinuxI2cDevice final : public I2cDevice {
 public:
  LinuxI2cDevice(std::string bus_path, std::uint8_t address);
  ~LinuxI2cDevice() override;
  LinuxI2cDevice(const LinuxI2cDevice&) = delete;
  LinuxI2cDevice& operator=(const LinuxI2cDevice&) = delete;

  [[nodiscard]] std::error_code open();
  [[nodiscard]] std::error_code write(std::span<const std::uint8_t> bytes) override;
  [[nodiscard]] std::error_code read(std::span<std::uint8_t> bytes) override;
  [[nodiscard]] std::string describe() const override;

 private:
  std::string path_;
  std::uint8_t address_;
  int fd_ = -1;
};

}  // namespace scorpion::vehicle::sensors
