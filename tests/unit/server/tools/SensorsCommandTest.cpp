#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "server/tools/SensorsCommand.hpp"

using scorpion::server::tools::sensors_command;

TEST(SensorsCommand, SimulatedChipsReadThroughTheRealDrivers) {
  std::ostringstream out, err;
  ASSERT_EQ(sensors_command({"sensors", "--simulated", "--density", "1029", "--json"}, out, err), 0)
      << err.str();
  const auto j = nlohmann::json::parse(out.str());
  ASSERT_EQ(j.size(), 2U);
  EXPECT_EQ(j[0]["status"], "found");
  EXPECT_EQ(j[0]["name"], "depth (Bar02, MS5837-02BA)");
  EXPECT_NEAR(j[0]["depth_m"].get<double>(), 2.0, 2e-4);
  EXPECT_NEAR(j[0]["temperature_c"].get<double>(), 12.0, 0.011);
  EXPECT_EQ(j[1]["name"], "hull (BMP388)");
  EXPECT_NEAR(j[1]["pressure_pa"].get<double>(), 101325.0, 0.05);
}

TEST(SensorsCommand, AMissingBusSaysWhatToDo) {
  std::ostringstream out, err;
  EXPECT_EQ(sensors_command({"sensors", "--bus", "/dev/i2c-no-such-bus"}, out, err), 3);
  const std::string s = out.str();
  EXPECT_NE(s.find("depth (MS5837) on /dev/i2c-no-such-bus @0x76: missing"), std::string::npos)
      << s;
  EXPECT_NE(s.find("hull (BMP388/390) on /dev/i2c-no-such-bus @0x77: missing"), std::string::npos);
  EXPECT_NE(s.find("what to do: enable I2C"), std::string::npos);
}

TEST(SensorsCommand, BadOptionsNameTheField) {
  std::ostringstream out, err;
  EXPECT_EQ(sensors_command({"sensors", "--depth-address", "0x99"}, out, err), 2);
  EXPECT_NE(err.str().find("--depth-address must be a 7-bit I2C address"), std::string::npos);
  std::ostringstream out2, err2;
  EXPECT_EQ(sensors_command({"sensors", "--density", "2000"}, out2, err2), 2);
  EXPECT_NE(err2.str().find("--density must be 900..1100"), std::string::npos);
}
