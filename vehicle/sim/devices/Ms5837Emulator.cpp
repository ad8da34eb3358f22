#include "vehicle/sim/devices/Ms5837Emulator.hpp"

#include "vehicle/sim/devices/RawCountSearch.hpp"

namespace scorpion::vehicle::sim::devices {
namespace {}  // namespace

Ms5837Emulator::Ms5837Emulator(const core::Clock& clock, const sensors::Ms5837Prom& prom,
                               sensors::Ms5837Model model)
    : clock_(clock), prom_(prom), model_(model) {}

sensors::Ms5837Prom Ms5837Emulator::datasheet_prom() {
  sensors::Ms5837Prom p;
  p.word = {0x0000, 46372, 43981, 29059, 27842, 31553, 28165};
  p.word[0] = static_cast<std::uint16_t>(sensors::ms5837_crc4(p) << 12U);
  return p;
}

void Ms5837Emulator::set_environment(double pressure_pa, double temperature_c) {
  pressure_pa_ = pressure_pa;
  temperature_c_ = temperature_c;
  raw_.reset();
}

void Ms5837Emulator::set_raw(std::uint32_t d1, std::uint32_t d2) {
  raw_ = {d1, d2};
}

void Ms5837Emulator::corrupt_prom_bit(int word, int bit) {
  prom_.word[static_cast<std::size_t>(word)] ^= static_cast<std::uint16_t>(1U << bit);
}

std::uint32_t Ms5837Emulator::raw_d2() const {
  if (raw_) return raw_->second;
  return raw_count_for(
      [&](std::uint32_t d2) {
        return sensors::ms5837_compensate(prom_, 0, d2, model_).temperature_c;
      },
      temperature_c_);
}

std::uint32_t Ms5837Emulator::raw_d1(std::uint32_t d2) const {
  if (raw_) return raw_->first;
  return raw_count_for(
      [&](std::uint32_t d1) {
        return sensors::ms5837_compensate(prom_, d1, d2, model_).pressure_pa;
      },
      pressure_pa_);
}

std::error_code Ms5837Emulator::write(std::span<const std::uint8_t> bytes) {
  if (!present_) return std::make_error_code(std::errc::no_such_device_or_address);
  if (bytes.size() != 1) return std::make_error_code(std::errc::invalid_argument);
  const std::uint8_t c = bytes[0];
  last_command_ = c;
  if ((c & 0xE0U) == 0x40U) {  // 0x40..0x4A D1, 0x50..0x5A D2
    const int steps = (c & 0x0FU) / 2;
    const std::uint32_t d2 = raw_d2();
    adc_ = (c & 0x10U) != 0 ? d2 : raw_d1(d2);
    // The datasheet's typical times (0.54 ms at OSR 256, doubling per step).
    adc_ready_ns_ = clock_.now_mono_ns() + (static_cast<std::int64_t>(540'000) << steps);
  }
  return {};
}

std::error_code Ms5837Emulator::read(std::span<std::uint8_t> bytes) {
  if (!present_) return std::make_error_code(std::errc::no_such_device_or_address);
  if (last_command_ >= 0xA0 && last_command_ <= 0xAE && bytes.size() == 2) {
    const std::uint16_t w = prom_.word[(last_command_ - 0xA0U) / 2U];
    bytes[0] = static_cast<std::uint8_t>(w >> 8U);
    bytes[1] = static_cast<std::uint8_t>(w & 0xFFU);
    return {};
  }
  if (last_command_ == 0x00 && bytes.size() == 3) {
    const std::uint32_t v = clock_.now_mono_ns() >= adc_ready_ns_ ? adc_ : 0;
    adc_ = 0;  // each conversion is read once
    bytes[0] = static_cast<std::uint8_t>(v >> 16U);
    bytes[1] = static_cast<std::uint8_t>(v >> 8U);
    bytes[2] = static_cast<std::uint8_t>(v);
    return {};
  }
  return std::make_error_code(std::errc::io_error);
}

}  // namespace scorpion::vehicle::sim::devices
