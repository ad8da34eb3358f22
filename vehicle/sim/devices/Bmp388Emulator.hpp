#pragma once

#include <array>
#include <cstdint>

#include "vehicle/core/Clock.hpp"
#include "vehicle/sensors/Bmp388Compensation.hpp"
#include "vehicle/sensors/I2cDevice.hpp"

namespace scorpion::vehicle::sim::devices {

// A BMP388/390 as the bus sees it: a register file with the chip id and trimming bytes, a
// forced measurement that sets the data-ready bits after its time on the injected clock, and
// raw counts that Bosch's compensation turns back into the given pressure and temperature.
class Bmp388Emulator final : public sensors::I2cDevice {
 public:
  Bmp388Emulator(const core::Clock& clock,
                 const std::array<std::uint8_t, sensors::kBmp388CalibrationBytes>& trimming,
                 std::uint8_t chip_id = 0x50);

  void set_environment(double pressure_pa, double temperature_c);
  void set_raw_data(const std::array<std::uint8_t, sensors::kBmp388DataBytes>& data);
  void set_present(bool present) { present_ = present; }

  [[nodiscard]] std::error_code write(std::span<const std::uint8_t> bytes) override;
  [[nodiscard]] std::error_code read(std::span<std::uint8_t> bytes) override;
  [[nodiscard]] std::string describe() const override { return "simulated BMP388 @0x77"; }

  // The trimming bytes of the real part in the reference vector.
  [[nodiscard]] static std::array<std::uint8_t, sensors::kBmp388CalibrationBytes>
  reference_trimming();

 private:
  void measure();

  const core::Clock& clock_;
  std::array<std::uint8_t, 128> regs_{};
  sensors::Bmp388Calibration cal_;
  double pressure_pa_ = 101325.0;
  double temperature_c_ = 25.0;
  bool fixed_data_ = false;
  std::uint8_t pointer_ = 0;
  std::int64_t ready_ns_ = -1;
  bool present_ = true;
};

}  // namespace scorpion::vehicle::sim::devices
