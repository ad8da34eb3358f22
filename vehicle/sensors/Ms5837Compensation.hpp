#pragma once

#include <array>
#include <cstdint>
#include <optional>

namespace scorpion::vehicle::sensors {

// The two pressure ranges of the MS5837 family; they share the command set but not the
// compensation's scale factors.
enum class Ms5837Model { k02BA, k30BA };

// The factory calibration: PROM words 0..6 (word 0 holds the CRC in its top four bits and the
// factory data; C1..C6 are words 1..6).
struct Ms5837Prom {
  std::array<std::uint16_t, 7> word{};
  [[nodiscard]] std::uint16_t c(int i) const { return word[static_cast<std::size_t>(i)]; }
};

// One compensated reading, with the datasheet's intermediate values so that tests can check
// each step against the datasheet's worked example.
struct Ms5837Reading {
  std::int64_t dT = 0;
  std::int64_t temp = 0;  // hundredths of a degree C, after second order
  std::int64_t off = 0;   // after second order
  std::int64_t sens = 0;  // after second order
  std::int64_t p = 0;     // in the model's unit: 0.01 mbar (02BA) or 0.1 mbar (30BA)
  double pressure_pa = 0;
  double temperature_c = 0;
};

// The 4-bit CRC of TE's application note AN520 over the seven PROM words (the CRC nibble of
// word 0 is zeroed for the computation).
[[nodiscard]] std::uint8_t ms5837_crc4(const Ms5837Prom& prom);
[[nodiscard]] inline std::uint8_t ms5837_stored_crc(const Ms5837Prom& prom) {
  return static_cast<std::uint8_t>(prom.word[0] >> 12);
}

// Model from C1, as Blue Robotics' driver tells the ranges apart: 02BA if 37000 < C1 <= 49000,
// 30BA if 26000 <= C1 <= 37000; anything else is not a part we know.
[[nodiscard]] std::optional<Ms5837Model> ms5837_model_from_c1(std::uint16_t c1);

// The datasheet compensation, first and second order (second order only below 20 C for the
// 02BA; both ranges for the 30BA), from the raw pressure D1 and temperature D2.
[[nodiscard]] Ms5837Reading ms5837_compensate(const Ms5837Prom& prom, std::uint32_t d1,
                                              std::uint32_t d2, Ms5837Model model);

// Depth below the surface from absolute pressure, as Blue Robotics' libraries compute it.
[[nodiscard]] double depth_from_pressure(double pressure_pa, double fluid_density_kg_m3,
                                         double surface_pressure_pa = 101300.0);

}  // namespace scorpion::vehicle::sensors
