#include "vehicle/sensors/Ms5837.hpp"

#include <algorithm>
#include <array>
#include <bit>

#include "vehicle/sensors/SensorError.hpp"

namespace scorpion::vehicle::sensors {
namespace {

constexpr std::int64_t kResetNs = 10'000'000;  // 2.8 ms in the datasheet, with margin

}  // namespace

Ms5837::Ms5837(I2cDevice& device, const core::Clock& clock, int oversampling)
    : device_(device), clock_(clock) {
  const int osr = std::clamp(oversampling, 256, 8192);
  const int steps = std::bit_width(static_cast<unsigned>(osr / 256)) - 1;  // 0..5
  osr_code_ = static_cast<std::uint8_t>(2 * steps);
  // 0.56 ms at OSR 256, doubling each step (17.2 ms at 8192), plus 10 % margin.
  conversion_ns_ = static_cast<std::int64_t>(600'000) << steps;
}

std::error_code Ms5837::init() {
  ready_ = false;
  const std::uint8_t reset[1] = {kReset};
  if (auto ec = device_.write(reset)) return ec;
  clock_.sleep_until_mono_ns(clock_.now_mono_ns() + kResetNs);
  for (std::size_t i = 0; i < prom_.word.size(); ++i) {
    std::array<std::uint8_t, 2> b{};
    if (auto ec = device_.read_register(static_cast<std::uint8_t>(kPromRead + 2 * i), b)) return ec;
    prom_.word[i] = static_cast<std::uint16_t>((b[0] << 8) | b[1]);
  }
  if (ms5837_crc4(prom_) != ms5837_stored_crc(prom_)) return SensorError::kCrcMismatch;
  const auto model = ms5837_model_from_c1(prom_.c(1));
  if (!model) return SensorError::kUnknownModel;
  model_ = *model;
  ready_ = true;
  return {};
}

std::error_code Ms5837::convert(std::uint8_t command, std::uint32_t& value) {
  const std::uint8_t c[1] = {static_cast<std::uint8_t>(command + osr_code_)};
  if (auto ec = device_.write(c)) return ec;
  clock_.sleep_until_mono_ns(clock_.now_mono_ns() + conversion_ns_);
  std::array<std::uint8_t, 3> b{};
  if (auto ec = device_.read_register(kAdcRead, b)) return ec;
  value =
      (static_cast<std::uint32_t>(b[0]) << 16U) | (static_cast<std::uint32_t>(b[1]) << 8U) | b[2];
  // The part answers 0 when read before its conversion ended.
  return value == 0 ? make_error_code(SensorError::kNotReady) : std::error_code{};
}

std::error_code Ms5837::read(Ms5837Reading& out) {
  if (!ready_) return SensorError::kNotInitialised;
  std::uint32_t d1 = 0, d2 = 0;
  if (auto ec = convert(kConvertD1, d1)) return ec;
  if (auto ec = convert(kConvertD2, d2)) return ec;
  out = ms5837_compensate(prom_, d1, d2, model_);
  return {};
}

}  // namespace scorpion::vehicle::sensors
