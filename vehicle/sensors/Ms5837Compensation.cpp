#include "vehicle/sensors/Ms5837Compensation.hpp"

namespace scorpion::vehicle::sensors {

std::uint8_t ms5837_crc4(const Ms5837Prom& prom) {
  std::array<std::uint16_t, 8> w{};
  for (std::size_t i = 0; i < prom.word.size(); ++i) w[i] = prom.word[i];
  w[0] &= 0x0FFF;
  unsigned rem = 0;
  for (std::size_t cnt = 0; cnt < 16; ++cnt) {
    rem ^= (cnt % 2 == 1) ? (w[cnt >> 1] & 0x00FFU) : (w[cnt >> 1] >> 8U);
    for (int bit = 8; bit > 0; --bit) {
      rem = (rem & 0x8000U) != 0 ? ((rem << 1U) ^ 0x3000U) : (rem << 1U);
      rem &= 0xFFFFU;
    }
  }
  return static_cast<std::uint8_t>((rem >> 12U) & 0xFU);
}

std::optional<Ms5837Model> ms5837_model_from_c1(std::uint16_t c1) {
  if (c1 > 37000 && c1 <= 49000) return Ms5837Model::k02BA;
  if (c1 >= 26000 && c1 <= 37000) return Ms5837Model::k30BA;
  return std::nullopt;
}

Ms5837Reading ms5837_compensate(const Ms5837Prom& prom, std::uint32_t d1, std::uint32_t d2,
                                Ms5837Model model) {
  const std::int64_t c1 = prom.c(1), c2 = prom.c(2), c3 = prom.c(3), c4 = prom.c(4), c5 = prom.c(5),
                     c6 = prom.c(6);
  Ms5837Reading r;
  r.dT = static_cast<std::int64_t>(d2) - c5 * 256;
  r.temp = 2000 + r.dT * c6 / (std::int64_t{1} << 23);
  const bool bar02 = model == Ms5837Model::k02BA;
  r.off = bar02 ? c2 * (std::int64_t{1} << 17) + (c4 * r.dT) / 64
                : c2 * (std::int64_t{1} << 16) + (c4 * r.dT) / 128;
  r.sens = bar02 ? c1 * (std::int64_t{1} << 16) + (c3 * r.dT) / 128
                 : c1 * (std::int64_t{1} << 15) + (c3 * r.dT) / 256;

  // Second order: the datasheets' corrections for the non-linearity away from 20 C.
  std::int64_t ti = 0, offi = 0, sensi = 0;
  const std::int64_t t20 = r.temp - 2000;
  if (bar02) {
    if (r.temp < 2000) {
      ti = 11 * r.dT * r.dT / (std::int64_t{1} << 35);
      offi = 31 * t20 * t20 / 8;
      sensi = 63 * t20 * t20 / 32;
    }
  } else if (r.temp < 2000) {
    ti = 3 * r.dT * r.dT / (std::int64_t{1} << 33);
    offi = 3 * t20 * t20 / 2;
    sensi = 5 * t20 * t20 / 8;
    if (r.temp < -1500) {
      const std::int64_t t15 = r.temp + 1500;
      offi += 7 * t15 * t15;
      sensi += 4 * t15 * t15;
    }
  } else {
    ti = 2 * r.dT * r.dT / (std::int64_t{1} << 37);
    offi = t20 * t20 / 16;
  }
  r.off -= offi;
  r.sens -= sensi;
  r.temp -= ti;
  const std::int64_t scaled = static_cast<std::int64_t>(d1) * r.sens / (std::int64_t{1} << 21);
  r.p = bar02 ? (scaled - r.off) / (std::int64_t{1} << 15)
              : (scaled - r.off) / (std::int64_t{1} << 13);
  // 02BA counts 0.01 mbar (= 1 Pa); 30BA counts 0.1 mbar (= 10 Pa).
  r.pressure_pa = bar02 ? static_cast<double>(r.p) : static_cast<double>(r.p) * 10.0;
  r.temperature_c = static_cast<double>(r.temp) / 100.0;
  return r;
}

double depth_from_pressure(double pressure_pa, double fluid_density_kg_m3,
                           double surface_pressure_pa) {
  return (pressure_pa - surface_pressure_pa) / (fluid_density_kg_m3 * 9.80665);
}

}  // namespace scorpion::vehicle::sensors
