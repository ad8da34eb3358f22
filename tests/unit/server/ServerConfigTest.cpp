#include <gtest/gtest.h>

#include "server/ServerConfig.hpp"

using namespace scorpion::server;

namespace {
std::string error_of(const char* text) {
  ServerConfig c;
  try {
    apply_config_json(nlohmann::json::parse(text), c, "test");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ServerConfig, AppliesKnownKeys) {
  ServerConfig c;
  apply_config_json(nlohmann::json::parse(R"({"server":{"port":0},"telemetry":{"rate_hz":10},
      "control":{"rate_hz":400,"initial_mode":"depth_hold"},"sim":{"current_ned":[0.1,0,0]}})"),
                    c, "test");
  EXPECT_EQ(c.port, 0);
  EXPECT_EQ(c.telemetry_hz, 10);
  EXPECT_EQ(c.control.rate_hz, 400);
  EXPECT_EQ(c.control.initial_mode, scorpion::vehicle::control::ControlMode::kDepthHold);
  EXPECT_DOUBLE_EQ(c.sim_current_ned[0], 0.1);
}

TEST(ServerConfig, ErrorsNameTheKeyTheValueAndWhatIsAllowed) {
  EXPECT_EQ(error_of(R"({"control":{"rate_hz":1000}})"),
            "test: key 'control.rate_hz' has value 1000: allowed 50 to 400");
  EXPECT_NE(error_of(R"({"control":{"warp":1}})").find("unknown key"), std::string::npos);
  EXPECT_NE(error_of(R"({"server":{"port":"80"}})").find("must be an integer"), std::string::npos);
  EXPECT_NE(error_of(R"({"control":{"initial_mode":"turbo"}})")
                .find("allowed: manual,stabilize,depth_hold"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"sim":{"current_ned":[0,0]}})").find("array of 3"), std::string::npos);
  EXPECT_NE(error_of(R"({"server":3})").find("section must be an object"), std::string::npos);
}

TEST(ServerConfig, ReferenceListsEveryKeyWithItsDefault) {
  const auto ref = config_reference();
  const auto j = config_json(ServerConfig{});
  for (const auto& [section, keys] : j.items()) {
    for (const auto& [key, value] : keys.items()) {
      EXPECT_NE(ref.find(section + "." + key + " ("), std::string::npos) << section << "." << key;
    }
  }
}
