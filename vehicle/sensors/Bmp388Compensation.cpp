#include "vehicle/sensors/Bmp388Compensation.hpp"

#include <cmath>

namespace scorpion::vehicle::sensors {
namespace {

std::uint16_t u16(const std::uint8_t* b) {
  return static_cast<std::uint16_t>(b[0] | (b[1] << 8));
}
std::int16_t i16(const std::uint8_t* b) {
  return static_cast<std::int16_t>(u16(b));
}
std::int8_t i8(std::uint8_t b) {
  return static_cast<std::int8_t>(b);
}

}  // namespace

Bmp388Calibration bmp388_calibration(
    const std::array<std::uint8_t, kBmp388CalibrationBytes>& regs) {
  const std::uint8_t* r = regs.data();
  Bmp388Calibration c;
  c.t1 = std::ldexp(u16(r + 0), 8);
  c.t2 = std::ldexp(u16(r + 2), -30);
  c.t3 = std::ldexp(i8(r[4]), -48);
  c.p1 = std::ldexp(i16(r + 5) - 16384.0, -20);
  c.p2 = std::ldexp(i16(r + 7) - 16384.0, -29);
  c.p3 = std::ldexp(i8(r[9]), -32);
  c.p4 = std::ldexp(i8(r[10]), -37);
  c.p5 = std::ldexp(u16(r + 11), 3);
  c.p6 = std::ldexp(u16(r + 13), -6);
  c.p7 = std::ldexp(i8(r[15]), -8);
  c.p8 = std::ldexp(i8(r[16]), -15);
  c.p9 = std::ldexp(i16(r + 17), -48);
  c.p10 = std::ldexp(i8(r[19]), -48);
  c.p11 = std::ldexp(i8(r[20]), -65);
  return c;
}

Bmp388Raw bmp388_raw(const std::array<std::uint8_t, kBmp388DataBytes>& regs) {
  const auto u24 = [&](std::size_t i) {
    return static_cast<std::uint32_t>(regs[i]) | (static_cast<std::uint32_t>(regs[i + 1]) << 8U) |
           (static_cast<std::uint32_t>(regs[i + 2]) << 16U);
  };
  return {u24(0), u24(3)};
}

Bmp388Reading bmp388_compensate(const Bmp388Calibration& c, Bmp388Raw raw) {
  const double dt = static_cast<double>(raw.temperature) - c.t1;
  const double t = dt * c.t2 + dt * dt * c.t3;
  const double up = static_cast<double>(raw.pressure);
  const double out1 = c.p5 + c.p6 * t + c.p7 * t * t + c.p8 * t * t * t;
  const double out2 = up * (c.p1 + c.p2 * t + c.p3 * t * t + c.p4 * t * t * t);
  const double out3 = up * up * (c.p9 + c.p10 * t) + up * up * up * c.p11;
  return {t, out1 + out2 + out3};
}

}  // namespace scorpion::vehicle::sensors
