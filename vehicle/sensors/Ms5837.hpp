#pragma once

#include <cstdint>
#include <system_error>

#include "vehicle/core/Clock.hpp"
#include "vehicle/sensors/I2cDevice.hpp"
#include "vehicle/sensors/Ms5837Compensation.hpp"

namespace scorpion::vehicle::sensors {

// The MS5837 (Bar02 / Bar30) driver: reset, PROM with CRC, then D1/D2 conversions at the
// chosen oversampling, waiting on the injected clock for each conversion.
class Ms5837 {
 public:
  inline static constexpr std::uint8_t kAddress = 0x76;
  inline static constexpr std::uint8_t kReset = 0x1E;
  inline static constexpr std::uint8_t kPromRead = 0xA0;   // + 2 * word
  inline static constexpr std::uint8_t kConvertD1 = 0x40;  // + oversampling code
  inline static constexpr std::uint8_t kConvertD2 = 0x50;
  inline static constexpr std::uint8_t kAdcRead = 0x00;

  // Oversampling 256..8192; the code is 2 * log2(osr / 256).
  Ms5837(I2cDevice& device, const core::Clock& clock, int oversampling = 8192);

  [[nodiscard]] std::error_code init();
  [[nodiscard]] std::error_code read(Ms5837Reading& out);

  [[nodiscard]] Ms5837Model model() const { return model_; }
  [[nodiscard]] const Ms5837Prom& prom() const { return prom_; }
  // Worst-case conversion time at this oversampling (datasheet), in nanoseconds.
  [[nodiscard]] std::int64_t conversion_ns() const { return conversion_ns_; }

 private:
  std::error_code convert(std::uint8_t command, std::uint32_t& value);

  I2cDevice& device_;
  const core::Clock& clock_;
  std::uint8_t osr_code_;
  std::int64_t conversion_ns_;
  Ms5837Prom prom_{};
  Ms5837Model model_ = Ms5837Model::k02BA;
  bool ready_ = false;
};

}  // namespace scorpion::vehicle::sensors
