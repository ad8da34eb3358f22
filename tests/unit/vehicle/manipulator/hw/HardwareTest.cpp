#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vehicle/manipulator/hw/Bts7960.hpp"
#include "vehicle/manipulator/hw/GpiodOutput.hpp"
#include "vehicle/manipulator/hw/IioAnalogInput.hpp"
#include "vehicle/manipulator/hw/SysfsPwm.hpp"

using namespace scorpion::vehicle::manipulator::hw;
namespace fs = std::filesystem;

namespace {

// A sysfs-shaped tree in a temporary folder: the files the kernel would show, which the real
// code writes and reads as it would on the Pi.
struct FakeSysfs {
  fs::path root;
  FakeSysfs() {
    root = fs::temp_directory_path() /
           ("scorpion-sysfs-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~FakeSysfs() { fs::remove_all(root); }
  void file(const fs::path& rel, const std::string& content) {
    fs::create_directories((root / rel).parent_path());
    std::ofstream(root / rel) << content;
  }
  std::string read(const fs::path& rel) const {
    std::ifstream in(root / rel);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void pwm_channel(int chip, int ch) {
    const fs::path d = "pwmchip" + std::to_string(chip) + "/pwm" + std::to_string(ch);
    for (const char* f : {"period", "duty_cycle", "enable"}) file(d / f, "0\n");
  }
};

// Records what the bridge's lines were told, in order.
struct RecordingPwm final : PwmOutput {
  std::vector<std::string>* log;
  std::string name;
  RecordingPwm(std::vector<std::string>* l, std::string n) : log(l), name(std::move(n)) {}
  std::error_code set_duty(double f) override {
    log->push_back(name + "=" + std::to_string(f).substr(0, 4));
    return {};
  }
  std::string describe() const override { return name; }
};
struct RecordingLine final : DigitalOutput {
  std::vector<std::string>* log;
  explicit RecordingLine(std::vector<std::string>* l) : log(l) {}
  std::error_code set(bool high) override {
    log->push_back(high ? "EN=1" : "EN=0");
    return {};
  }
  std::string describe() const override { return "EN"; }
};

}  // namespace

TEST(SysfsPwm, ExportsSetsThePeriodAndDrivesTheDuty) {
  FakeSysfs t;
  t.file("pwmchip0/export", "");
  t.pwm_channel(0, 1);  // as if the export had already created pwm1
  {
    SysfsPwm pwm((t.root / "pwmchip0").string(), 1, 50'000);  // 20 kHz, above hearing
    ASSERT_FALSE(pwm.open());
    EXPECT_EQ(t.read("pwmchip0/pwm1/period"), "50000");
    EXPECT_EQ(t.read("pwmchip0/pwm1/enable"), "0\n");
    ASSERT_FALSE(pwm.set_duty(0.25));
    EXPECT_EQ(t.read("pwmchip0/pwm1/duty_cycle"), "12500");
    EXPECT_EQ(t.read("pwmchip0/pwm1/enable"), "1");
    ASSERT_FALSE(pwm.set_duty(7.0));  // clamped
    EXPECT_EQ(t.read("pwmchip0/pwm1/duty_cycle"), "50000");
  }
  // Closing leaves the motor unpowered.
  EXPECT_EQ(t.read("pwmchip0/pwm1/duty_cycle"), "0");
  EXPECT_EQ(t.read("pwmchip0/pwm1/enable"), "0");
}

TEST(SysfsPwm, MissingChipOrChannelIsAnError) {
  FakeSysfs t;
  SysfsPwm none((t.root / "pwmchip9").string(), 0, 50'000);
  EXPECT_EQ(none.open(), std::errc::no_such_device);
  t.file("pwmchip0/export", "");
  SysfsPwm unexported((t.root / "pwmchip0").string(), 3, 50'000);
  // The export is written, but no kernel makes pwm3 appear here.
  EXPECT_EQ(unexported.open(), std::errc::no_such_device);
  EXPECT_EQ(t.read("pwmchip0/export"), "3");
  EXPECT_EQ(unexported.set_duty(0.5), std::errc::bad_file_descriptor);
}

TEST(IioAnalogInput, RawTimesScaleInMillivolts) {
  FakeSysfs t;
  t.file("iio:device0/in_voltage2_raw", "1234\n");
  t.file("iio:device0/in_voltage_scale", "0.125000000\n");  // an ADS1115 at +-4.096 V
  IioAnalogInput adc((t.root / "iio:device0").string(), 2);
  double v = 0;
  ASSERT_FALSE(adc.read_volts(v));
  EXPECT_NEAR(v, 0.15425, 1e-12);
  t.file("iio:device0/in_voltage2_raw", "garbage\n");
  EXPECT_EQ(adc.read_volts(v), std::errc::illegal_byte_sequence);
  IioAnalogInput missing((t.root / "iio:device7").string(), 0);
  EXPECT_EQ(missing.read_volts(v), std::errc::no_such_file_or_directory);
}

TEST(Bts7960, NeverDrivesBothSidesAndStopsDisabled) {
  std::vector<std::string> log;
  RecordingPwm r(&log, "R"), l(&log, "L");
  RecordingLine en(&log);
  Bts7960 bridge({&r, &l, &en, nullptr});
  ASSERT_FALSE(bridge.drive(0.5));
  ASSERT_FALSE(bridge.drive(-0.75));
  ASSERT_FALSE(bridge.drive(std::nan("")));
  const std::vector<std::string> want = {"L=0.00", "EN=1",   "R=0.50",  // forward
                                         "R=0.00", "L=0.75",            // reverse
                                         "R=0.00", "L=0.00", "EN=0"};   // NaN: stop
  EXPECT_EQ(log, want);
  double a = 0;
  EXPECT_EQ(bridge.read_current(a), std::errc::not_supported);
}

TEST(Bts7960, CurrentSenseThroughTheAdc) {
  FakeSysfs t;
  t.file("iio:device0/in_voltage0_raw", "2400");
  t.file("iio:device0/in_voltage0_scale", "0.125");
  IioAnalogInput adc((t.root / "iio:device0").string(), 0);
  std::vector<std::string> log;
  RecordingPwm r(&log, "R"), l(&log, "L");
  RecordingLine en(&log);
  Bts7960 bridge({&r, &l, &en, &adc});
  double amps = 0;
  ASSERT_FALSE(bridge.read_current(amps));
  EXPECT_NEAR(amps, 0.3 * 8.5, 1e-12);  // 300 mV at the sense pin
}

TEST(GpiodOutput, AMissingChipIsAClearError) {
  GpiodOutput line("/dev/gpiochip-no-such-chip", 17);
  const auto ec = line.open();
  EXPECT_TRUE(ec);
  EXPECT_EQ(line.set(true), std::errc::bad_file_descriptor);
  EXPECT_EQ(line.describe(), "/dev/gpiochip-no-such-chip line 17");
}
