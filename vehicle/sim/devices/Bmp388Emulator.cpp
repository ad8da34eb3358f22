#include "vehicle/sim/devices/Bmp388Emulator.hpp"

#include "vehicle/sim/devices/RawCountSearch.hpp"

#include <algorithm>

namespace scorpion::vehicle::sim::devices {
namespace {

constexpr std::uint8_t kStatus = 0x03;
constexpr std::uint8_t kPowerControl = 0x1B;
constexpr std::int64_t kMeasurementNs = 19'000'000;  // x8 pressure, x1 temperature

void put24(std::uint8_t* r, std::uint32_t v) {
  r[0] = static_cast<std::uint8_t>(v);
  r[1] = static_cast<std::uint8_t>(v >> 8U);
  r[2] = static_cast<std::uint8_t>(v >> 16U);
}

}  // namespace

std::array<std::uint8_t, sensors::kBmp388CalibrationBytes> Bmp388Emulator::reference_trimming() {
  return {0x23, 0x6B, 0x58, 0x49, 0xF6, 0x5C, 0xFF, 0xCE, 0xF4, 0x23, 0x00,
          0xEA, 0x63, 0x6E, 0x79, 0xF3, 0xF6, 0xAA, 0x43, 0x12, 0xC4};
}

Bmp388Emulator::Bmp388Emulator(
    const core::Clock& clock,
    const std::array<std::uint8_t, sensors::kBmp388CalibrationBytes>& trimming,
    std::uint8_t chip_id)
    : clock_(clock), cal_(sensors::bmp388_calibration(trimming)) {
  regs_[0x00] = chip_id;
  std::copy(trimming.begin(), trimming.end(), regs_.begin() + sensors::kBmp388CalibrationRegister);
}

void Bmp388Emulator::set_environment(double pressure_pa, double temperature_c) {
  pressure_pa_ = pressure_pa;
  temperature_c_ = temperature_c;
  fixed_data_ = false;
}

void Bmp388Emulator::set_raw_data(const std::array<std::uint8_t, sensors::kBmp388DataBytes>& data) {
  std::copy(data.begin(), data.end(), regs_.begin() + sensors::kBmp388DataRegister);
  fixed_data_ = true;
}

void Bmp388Emulator::measure() {
  if (fixed_data_) return;
  sensors::Bmp388Raw raw;
  raw.temperature = raw_count_for(
      [&](std::uint32_t t) {
        return sensors::bmp388_compensate(cal_, {0, t}).temperature_c;
      },
      temperature_c_);
  raw.pressure = raw_count_for(
      [&](std::uint32_t p) {
        return sensors::bmp388_compensate(cal_, {p, raw.temperature}).pressure_pa;
      },
      pressure_pa_);
  put24(&regs_[sensors::kBmp388DataRegister], raw.pressure);
  put24(&regs_[sensors::kBmp388DataRegister + 3], raw.temperature);
}

std::error_code Bmp388Emulator::write(std::span<const std::uint8_t> bytes) {
  if (!present_) return std::make_error_code(std::errc::no_such_device_or_address);
  if (bytes.empty()) return std::make_error_code(std::errc::invalid_argument);
  pointer_ = bytes[0];
  if (bytes.size() >= 2) {
    regs_[pointer_ & 0x7FU] = bytes[1];
    if (pointer_ == kPowerControl && (bytes[1] & 0x30U) == 0x10U) {  // forced mode
      regs_[kStatus] = 0x10;                                         // command ready, data not yet
      ready_ns_ = clock_.now_mono_ns() + kMeasurementNs;
      measure();
    }
  }
  return {};
}

std::error_code Bmp388Emulator::read(std::span<std::uint8_t> bytes) {
  if (!present_) return std::make_error_code(std::errc::no_such_device_or_address);
  if (ready_ns_ >= 0 && clock_.now_mono_ns() >= ready_ns_) regs_[kStatus] = 0x70;
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = regs_[(pointer_ + i) & 0x7FU];
  return {};
}

}  // namespace scorpion::vehicle::sim::devices
