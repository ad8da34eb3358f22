#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <system_error>

namespace scorpion::vehicle::sensors {

// One device at one address on an I2C bus: the drivers speak only this, so the same driver
// code runs on /dev/i2c-N and against a simulated chip.
class I2cDevice {
 public:
  virtual ~I2cDevice() = default;
  [[nodiscard]] virtual std::error_code write(std::span<const std::uint8_t> bytes) = 0;
  [[nodiscard]] virtual std::error_code read(std::span<std::uint8_t> bytes) = 0;
  // "/dev/i2c-1 @0x76", for messages that say which device failed.
  [[nodiscard]] virtual std::string describe() const = 0;

  // Register read: write the register address, then read (a repeated start on most buses).
  [[nodiscard]] std::error_code read_register(std::uint8_t reg, std::span<std::uint8_t> out) {
    const std::uint8_t r[1] = {reg};
    if (auto ec = write(r)) return ec;
    return read(out);
  }
  [[nodiscard]] std::error_code write_register(std::uint8_t reg, std::uint8_t value) {
    const std::uint8_t b[2] = {reg, value};
    return write(b);
  }
};

}  // namespace scorpion::vehicle::sensors
