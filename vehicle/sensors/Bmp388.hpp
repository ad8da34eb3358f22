#pragma once

#include <cstdint>
#include <system_error>

#include "vehicle/core/Clock.hpp"
#include "vehicle/sensors/Bmp388Compensation.hpp"
#include "vehicle/sensors/I2cDevice.hpp"

namespace scorpion::vehicle::sensors {

// The BMP388/390 driver for the hull's pressure and temperature: chip id, soft reset, the
// trimming bytes, then one forced-mode measurement per read (pressure x8, temperature x1),
// waiting on the injected clock and checking the data-ready bits.
class Bmp388 {
 public:
  inline static constexpr std::uint8_t kAddress = 0x77;
  inline static constexpr std::uint8_t kChipIdRegister = 0x00;
  inline static constexpr std::uint8_t kStatusRegister = 0x03;
  inline static constexpr std::uint8_t kPowerControl = 0x1B;
  inline static constexpr std::uint8_t kOversampling = 0x1C;
  inline static constexpr std::uint8_t kCommand = 0x7E;
  inline static constexpr std::uint8_t kSoftReset = 0xB6;
  inline static constexpr std::uint8_t kChipIdBmp388 = 0x50;
  inline static constexpr std::uint8_t kChipIdBmp390 = 0x60;
  // Pressure and temperature enabled, forced mode.
  inline static constexpr std::uint8_t kForcedMeasurement = 0x13;
  inline static constexpr std::uint8_t kDataReady = 0x60;  // drdy_press | drdy_temp

  Bmp388(I2cDevice& device, const core::Clock& clock);

  [[nodiscard]] std::error_code init();
  [[nodiscard]] std::error_code read(Bmp388Reading& out);

  [[nodiscard]] std::uint8_t chip_id() const { return chip_id_; }
  [[nodiscard]] const Bmp388Calibration& calibration() const { return cal_; }
  // Datasheet measurement time for x8 pressure and x1 temperature, with margin.
  inline static constexpr std::int64_t kMeasurementNs = 25'000'000;

 private:
  I2cDevice& device_;
  const core::Clock& clock_;
  Bmp388Calibration cal_{};
  std::uint8_t chip_id_ = 0;
  bool ready_ = false;
};

}  // namespace scorpion::vehicle::sensors
