#include <gtest/gtest.h>

#include "vehicle/core/ManualClock.hpp"
#include "vehicle/sensors/Bmp388.hpp"
#include "vehicle/sensors/LeakDebouncer.hpp"
#include "vehicle/sensors/Ms5837.hpp"
#include "vehicle/sensors/SensorError.hpp"
#include "vehicle/sim/devices/Bmp388Emulator.hpp"
#include "vehicle/sim/devices/Ms5837Emulator.hpp"

using namespace scorpion::vehicle;
using sensors::SensorError;
using sim::devices::Bmp388Emulator;
using sim::devices::Ms5837Emulator;

TEST(Ms5837Driver, ReadsTheDatasheetExampleThroughTheBus) {
  core::ManualClock clock;
  Ms5837Emulator chip(clock, Ms5837Emulator::datasheet_prom(), sensors::Ms5837Model::k02BA);
  chip.set_raw(6465444, 8077636);
  sensors::Ms5837 bar02(chip, clock);
  ASSERT_FALSE(bar02.init());
  EXPECT_EQ(bar02.model(), sensors::Ms5837Model::k02BA);
  sensors::Ms5837Reading r;
  const auto t0 = clock.now_mono_ns();
  ASSERT_FALSE(bar02.read(r));
  EXPECT_EQ(r.p, 110002);
  EXPECT_DOUBLE_EQ(r.temperature_c, 20.0);
  // Two conversions at OSR 8192, each waited for on the clock (17.2 ms typical per datasheet).
  EXPECT_GE(clock.now_mono_ns() - t0, 2 * 17'280'000);
}

TEST(Ms5837Driver, FollowsTheEnvironmentToAPascal) {
  core::ManualClock clock;
  Ms5837Emulator chip(clock, Ms5837Emulator::datasheet_prom(), sensors::Ms5837Model::k02BA);
  sensors::Ms5837 bar02(chip, clock);
  ASSERT_FALSE(bar02.init());
  for (const double depth : {0.0, 0.5, 3.0, 9.5}) {
    for (const double temp : {4.0, 15.0, 28.0}) {
      const double p = 101300.0 + 1029.0 * 9.80665 * depth;
      chip.set_environment(p, temp);
      sensors::Ms5837Reading r;
      ASSERT_FALSE(bar02.read(r));
      EXPECT_NEAR(r.pressure_pa, p, 1.0) << depth << " m " << temp << " C";
      EXPECT_NEAR(r.temperature_c, temp, 0.011);
      EXPECT_NEAR(sensors::depth_from_pressure(r.pressure_pa, 1029.0), depth, 1.5e-4);
    }
  }
}

TEST(Ms5837Driver, FasterOversamplingStillWaitsLongEnough) {
  core::ManualClock clock;
  Ms5837Emulator chip(clock, Ms5837Emulator::datasheet_prom(), sensors::Ms5837Model::k02BA);
  chip.set_environment(120000.0, 10.0);
  for (const int osr : {256, 512, 1024, 2048, 4096}) {
    sensors::Ms5837 s(chip, clock, osr);
    ASSERT_FALSE(s.init());
    sensors::Ms5837Reading r;
    EXPECT_FALSE(s.read(r)) << osr;
  }
}

TEST(Ms5837Driver, BadPromMissingPartAndUnreadSensorAreErrors) {
  core::ManualClock clock;
  Ms5837Emulator chip(clock, Ms5837Emulator::datasheet_prom(), sensors::Ms5837Model::k02BA);
  sensors::Ms5837 s(chip, clock);
  sensors::Ms5837Reading r;
  EXPECT_EQ(s.read(r), SensorError::kNotInitialised);
  chip.corrupt_prom_bit(2, 5);
  const auto ec = s.init();
  EXPECT_EQ(ec, SensorError::kCrcMismatch);
  EXPECT_NE(ec.message().find("wiring"), std::string::npos);
  chip.corrupt_prom_bit(2, 5);
  chip.set_present(false);
  EXPECT_EQ(s.init(), std::errc::no_such_device_or_address);
}

TEST(Bmp388Driver, ReadsTheReferenceVectorThroughTheBus) {
  core::ManualClock clock;
  Bmp388Emulator chip(clock, Bmp388Emulator::reference_trimming());
  chip.set_raw_data({0x97, 0x9F, 0x6D, 0x73, 0xD8, 0x85});
  sensors::Bmp388 hull(chip, clock);
  ASSERT_FALSE(hull.init());
  EXPECT_EQ(hull.chip_id(), sensors::Bmp388::kChipIdBmp388);
  sensors::Bmp388Reading r;
  ASSERT_FALSE(hull.read(r));
  EXPECT_NEAR(r.temperature_c, 30.4993, 5e-5);
  EXPECT_NEAR(r.pressure_pa, 100876.006, 5e-4);
}

TEST(Bmp388Driver, FollowsTheHullAndKnowsTheBmp390) {
  core::ManualClock clock;
  Bmp388Emulator chip(clock, Bmp388Emulator::reference_trimming(), sensors::Bmp388::kChipIdBmp390);
  sensors::Bmp388 hull(chip, clock);
  ASSERT_FALSE(hull.init());
  for (const double p : {95000.0, 101325.0, 104000.0}) {
    chip.set_environment(p, 31.5);
    sensors::Bmp388Reading r;
    ASSERT_FALSE(hull.read(r));
    EXPECT_NEAR(r.pressure_pa, p, 0.05);
    EXPECT_NEAR(r.temperature_c, 31.5, 0.01);
  }
}

TEST(Bmp388Driver, WrongChipAndMissingPart) {
  core::ManualClock clock;
  Bmp388Emulator other(clock, Bmp388Emulator::reference_trimming(), 0x58);  // a BMP280's id
  sensors::Bmp388 s(other, clock);
  EXPECT_EQ(s.init(), SensorError::kWrongChipId);
  Bmp388Emulator gone(clock, Bmp388Emulator::reference_trimming());
  gone.set_present(false);
  sensors::Bmp388 g(gone, clock);
  EXPECT_EQ(g.init(), std::errc::no_such_device_or_address);
}

TEST(LeakDebouncer, SplashIsIgnoredAndWaterIsNot) {
  sensors::LeakDebouncer d(200'000'000, 2'000'000'000);
  std::int64_t t = 0;
  const auto step = [&](bool wet, int ms) {
    bool s = false;
    for (int i = 0; i < ms; i += 10, t += 10'000'000) s = d.update(wet, t);
    return s;
  };
  EXPECT_FALSE(step(true, 150));  // a 150 ms splash
  EXPECT_FALSE(step(false, 50));
  EXPECT_FALSE(step(true, 190));
  EXPECT_TRUE(step(true, 30));     // wet without a break for 200 ms
  EXPECT_TRUE(step(false, 1500));  // still reported while it dries
  EXPECT_TRUE(step(true, 10));     // wet again restarts the dry time
  EXPECT_FALSE(step(false, 2010));
}
