#include <gtest/gtest.h>

#include <array>

#include "vehicle/sensors/Bmp388Compensation.hpp"
#include "vehicle/sensors/Ms5837Compensation.hpp"
#include "vehicle/sim/devices/Ms5837Emulator.hpp"

using namespace scorpion::vehicle::sensors;
using scorpion::vehicle::sim::devices::Ms5837Emulator;

TEST(Ms5837Compensation, DatasheetWorkedExample) {
  // TE's MS5837-02BA datasheet: C1..C6, D1, D2 and every intermediate value.
  const Ms5837Prom prom = Ms5837Emulator::datasheet_prom();
  const auto r = ms5837_compensate(prom, 6465444, 8077636, Ms5837Model::k02BA);
  EXPECT_EQ(r.dT, 68);
  EXPECT_EQ(r.temp, 2000);
  EXPECT_EQ(r.off, 5764707214);
  EXPECT_EQ(r.sens, 3039050829);
  EXPECT_EQ(r.p, 110002);
  EXPECT_DOUBLE_EQ(r.pressure_pa, 110002.0);  // 1100.02 mbar
  EXPECT_DOUBLE_EQ(r.temperature_c, 20.0);
}

TEST(Ms5837Compensation, SecondOrderOnlyBelowTwentyDegrees) {
  const Ms5837Prom prom = Ms5837Emulator::datasheet_prom();
  // D2 lower by 100000 counts: dT = -99932, TEMP = 2000 - 335 = 1665 before second order.
  const auto cold = ms5837_compensate(prom, 6465444, 7977636, Ms5837Model::k02BA);
  const std::int64_t dT = 7977636 - 31553LL * 256;
  const std::int64_t t1 = 2000 + dT * 28165 / (1LL << 23);
  const std::int64_t ti = 11 * dT * dT / (1LL << 35);
  EXPECT_EQ(cold.temp, t1 - ti);
  const std::int64_t off1 = 43981LL * (1LL << 17) + 27842LL * dT / 64;
  EXPECT_EQ(cold.off, off1 - 31 * (t1 - 2000) * (t1 - 2000) / 8);
  // Above 20 C the 02BA has no correction: OFF is the first-order value.
  const auto warm = ms5837_compensate(prom, 6465444, 8177636, Ms5837Model::k02BA);
  const std::int64_t dTw = 8177636 - 31553LL * 256;
  EXPECT_EQ(warm.off, 43981LL * (1LL << 17) + 27842LL * dTw / 64);
}

TEST(Ms5837Compensation, ModelFromC1AndCrc) {
  EXPECT_EQ(ms5837_model_from_c1(46372), Ms5837Model::k02BA);
  EXPECT_EQ(ms5837_model_from_c1(34982), Ms5837Model::k30BA);
  EXPECT_EQ(ms5837_model_from_c1(37000), Ms5837Model::k30BA);
  EXPECT_EQ(ms5837_model_from_c1(37001), Ms5837Model::k02BA);
  EXPECT_FALSE(ms5837_model_from_c1(12000).has_value());
  EXPECT_FALSE(ms5837_model_from_c1(50000).has_value());
  Ms5837Prom p = Ms5837Emulator::datasheet_prom();
  EXPECT_EQ(ms5837_crc4(p), ms5837_stored_crc(p));
  p.word[3] ^= 0x0100;
  EXPECT_NE(ms5837_crc4(p), ms5837_stored_crc(p));
}

TEST(Ms5837Compensation, DepthFreshAndSalt) {
  // 1 m of fresh water is 997 * 9.80665 Pa above the surface's 101300 Pa.
  EXPECT_NEAR(depth_from_pressure(101300.0 + 997.0 * 9.80665, 997.0), 1.0, 1e-12);
  EXPECT_NEAR(depth_from_pressure(101300.0 + 1029.0 * 9.80665 * 10, 1029.0), 10.0, 1e-12);
}

TEST(Bmp388Compensation, RealDeviceVector) {
  const std::array<std::uint8_t, kBmp388CalibrationBytes> cal = {
      0x23, 0x6B, 0x58, 0x49, 0xF6, 0x5C, 0xFF, 0xCE, 0xF4, 0x23, 0x00,
      0xEA, 0x63, 0x6E, 0x79, 0xF3, 0xF6, 0xAA, 0x43, 0x12, 0xC4};
  const std::array<std::uint8_t, kBmp388DataBytes> data = {0x97, 0x9F, 0x6D, 0x73, 0xD8, 0x85};
  const auto raw = bmp388_raw(data);
  EXPECT_EQ(raw.pressure, 0x6D9F97U);
  EXPECT_EQ(raw.temperature, 0x85D873U);
  const auto r = bmp388_compensate(bmp388_calibration(cal), raw);
  EXPECT_NEAR(r.temperature_c, 30.4993, 5e-5);
  EXPECT_NEAR(r.pressure_pa, 100876.006, 5e-4);
}
