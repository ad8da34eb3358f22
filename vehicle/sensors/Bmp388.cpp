#include "vehicle/sensors/Bmp388.hpp"

#include <array>

#include "vehicle/sensors/SensorError.hpp"

namespace scorpion::vehicle::sensors {
namespace {

constexpr std::int64_t kResetNs = 10'000'000;  // 2 ms start-up in the datasheet, with margin
constexpr int kReadyPolls = 3;
constexpr std::int64_t kPollNs = 5'000'000;

}  // namespace

Bmp388::Bmp388(I2cDevice& device, const core::Clock& clock) : device_(device), clock_(clock) {}

std::error_code Bmp388::init() {
  ready_ = false;
  std::array<std::uint8_t, 1> id{};
  if (auto ec = device_.read_register(kChipIdRegister, id)) return ec;
  if (id[0] != kChipIdBmp388 && id[0] != kChipIdBmp390) return SensorError::kWrongChipId;
  chip_id_ = id[0];
  if (auto ec = device_.write_register(kCommand, kSoftReset)) return ec;
  clock_.sleep_until_mono_ns(clock_.now_mono_ns() + kResetNs);
  std::array<std::uint8_t, kBmp388CalibrationBytes> regs{};
  if (auto ec = device_.read_register(kBmp388CalibrationRegister, regs)) return ec;
  cal_ = bmp388_calibration(regs);
  // osr_p x8 (3), osr_t x1 (0): the resolution Bosch recommends for indoor navigation.
  if (auto ec = device_.write_register(kOversampling, 0x03)) return ec;
  ready_ = true;
  return {};
}

std::error_code Bmp388::read(Bmp388Reading& out) {
  if (!ready_) return SensorError::kNotInitialised;
  if (auto ec = device_.write_register(kPowerControl, kForcedMeasurement)) return ec;
  clock_.sleep_until_mono_ns(clock_.now_mono_ns() + kMeasurementNs);
  std::array<std::uint8_t, 1> status{};
  for (int i = 0;; ++i) {
    if (auto ec = device_.read_register(kStatusRegister, status)) return ec;
    if ((status[0] & kDataReady) == kDataReady) break;
    if (i + 1 == kReadyPolls) return SensorError::kNotReady;
    clock_.sleep_until_mono_ns(clock_.now_mono_ns() + kPollNs);
  }
  std::array<std::uint8_t, kBmp388DataBytes> data{};
  if (auto ec = device_.read_register(kBmp388DataRegister, data)) return ec;
  out = bmp388_compensate(cal_, bmp388_raw(data));
  return {};
}

}  // namespace scorpion::vehicle::sensors
