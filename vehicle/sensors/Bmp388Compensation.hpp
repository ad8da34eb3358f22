#pragma once

#include <array>
#include <cstdint>

namespace scorpion::vehicle::sensors {

// The BMP388/390's trimming coefficients, scaled to floating point as Bosch's datasheet
// (section 8.4) defines them, from the 21 calibration bytes at registers 0x31..0x45.
struct Bmp388Calibration {
  double t1 = 0, t2 = 0, t3 = 0;
  double p1 = 0, p2 = 0, p3 = 0, p4 = 0, p5 = 0, p6 = 0, p7 = 0, p8 = 0, p9 = 0, p10 = 0, p11 = 0;
};

inline constexpr std::uint8_t kBmp388CalibrationRegister = 0x31;
inline constexpr std::size_t kBmp388CalibrationBytes = 21;
inline constexpr std::uint8_t kBmp388DataRegister = 0x04;
inline constexpr std::size_t kBmp388DataBytes = 6;

[[nodiscard]] Bmp388Calibration bmp388_calibration(
    const std::array<std::uint8_t, kBmp388CalibrationBytes>& regs);

struct Bmp388Reading {
  double temperature_c = 0;
  double pressure_pa = 0;
};

// Raw 24-bit pressure and temperature from the six data bytes (0x04..0x09, LSB first).
struct Bmp388Raw {
  std::uint32_t pressure = 0;
  std::uint32_t temperature = 0;
};
[[nodiscard]] Bmp388Raw bmp388_raw(const std::array<std::uint8_t, kBmp388DataBytes>& regs);

// Bosch's floating-point compensation: temperature first, since pressure depends on it.
[[nodiscard]] Bmp388Reading bmp388_compensate(const Bmp388Calibration& cal, Bmp388Raw raw);

}  // namespace scorpion::vehicle::sensors
