#pragma once

#include <cstdint>
#include <optional>

#include "vehicle/core/Clock.hpp"
#include "vehicle/sensors/I2cDevice.hpp"
#include "vehicle/sensors/Ms5837Compensation.hpp"

namespace scorpion::vehicle::sim::devices {

// An MS5837 as the bus sees it: the command set, a PROM with its CRC, conversions that take
// their datasheet time on the injected clock (an early ADC read answers 0, as the part does),
// and raw counts that the datasheet compensation turns back into the pressure and temperature
// it is given. The real driver runs against it unchanged.
class Ms5837Emulator final : public sensors::I2cDevice {
 public:
  Ms5837Emulator(const core::Clock& clock, const sensors::Ms5837Prom& prom,
                 sensors::Ms5837Model model);

  // The physical state the next conversions measure.
  void set_environment(double pressure_pa, double temperature_c);
  // Fixed raw counts instead (the datasheet's worked example, say).
  void set_raw(std::uint32_t d1, std::uint32_t d2);
  // Corrupts one PROM bit, as a bad bus or part would.
  void corrupt_prom_bit(int word, int bit);
  void set_present(bool present) { present_ = present; }

  [[nodiscard]] std::error_code write(std::span<const std::uint8_t> bytes) override;
  [[nodiscard]] std::error_code read(std::span<std::uint8_t> bytes) override;
  [[nodiscard]] std::string describe() const override { return "simulated MS5837 @0x76"; }

  // A PROM whose C1..C6 are the datasheet example's, with the CRC filled in.
  [[nodiscard]] static sensors::Ms5837Prom datasheet_prom();

 private:
  [[nodiscard]] std::uint32_t raw_d2() const;
  [[nodiscard]] std::uint32_t raw_d1(std::uint32_t d2) const;

  const core::Clock& clock_;
  sensors::Ms5837Prom prom_;
  sensors::Ms5837Model model_;
  double pressure_pa_ = 101325.0;
  double temperature_c_ = 20.0;
  std::optional<std::pair<std::uint32_t, std::uint32_t>> raw_;
  std::uint8_t last_command_ = 0;
  std::uint32_t adc_ = 0;
  std::int64_t adc_ready_ns_ = 0;
  bool present_ = true;
};

}  // namespace scorpion::vehicle::sim::devices
