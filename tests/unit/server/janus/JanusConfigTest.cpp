#include "server/janus/JanusConfig.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using nlohmann::json;
using scorpion::server::janus::apply_janus_section;
using scorpion::server::janus::JanusConfig;

namespace {

std::string error_of(const json& body) {
  JanusConfig c;
  try {
    apply_janus_section(body, c, "config file 'x.json'");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(JanusConfig, ReadsTheSection) {
  JanusConfig c;
  apply_janus_section(json::parse(R"({"url":"http://10.0.0.2:8088/janus",
      "cameras":{"front":{"port":5004,"mountpoint_id":1},"wide":{"port":5006,"mountpoint_id":2}}})"),
                      c, "test");
  EXPECT_TRUE(c.configured());
  ASSERT_EQ(c.cameras.size(), 2U);
  EXPECT_EQ(c.cameras[0].id, "front");
  EXPECT_EQ(c.cameras[0].port, 5004);
  EXPECT_EQ(c.cameras[1].mountpoint, 2U);
  EXPECT_EQ(c.cameras[0].rtcp_port, 5005);  // port + 1 unless given
  EXPECT_EQ(c.cameras[1].rtcp_port, 5007);
  EXPECT_FALSE(JanusConfig{}.configured());
}

TEST(JanusConfig, TheRtcpPortCanBeGivenOrTurnedOffAndNeverSharesAPort) {
  JanusConfig c;
  apply_janus_section(json::parse(R"({"url":"http://x/janus", "cameras":{
      "a":{"port":5004,"mountpoint_id":1,"rtcp_port":6000},"b":{"port":5005,"mountpoint_id":2,"rtcp_port":0}}})"),
                      c, "test");
  EXPECT_EQ(c.cameras[0].rtcp_port, 6000);
  EXPECT_EQ(c.cameras[1].rtcp_port, 0);
  EXPECT_EQ(scorpion::server::janus::janus_section_json(c)["cameras"]["a"]["rtcp_port"], 6000);
  // b's port is a's default RTCP port.
  const auto clash = error_of(json::parse(
      R"({"url":"http://x/janus","cameras":{"a":{"port":5004,"mountpoint_id":1},"b":{"port":5005,"mountpoint_id":2}}})"));
  EXPECT_NE(clash.find("janus.cameras.b.port"), std::string::npos) << clash;
  EXPECT_NE(clash.find("port + 1"), std::string::npos) << clash;
  const auto self = error_of(json::parse(
      R"({"url":"http://x/janus","cameras":{"a":{"port":5004,"mountpoint_id":1,"rtcp_port":5004}}})"));
  EXPECT_NE(self.find("janus.cameras.a.rtcp_port"), std::string::npos) << self;
  const auto range = error_of(json::parse(
      R"({"url":"http://x/janus","cameras":{"a":{"port":5004,"mountpoint_id":1,"rtcp_port":-1}}})"));
  EXPECT_NE(range.find("or 0 for no keyframe requests"), std::string::npos) << range;
}

TEST(JanusConfig, NamesTheKeyAndWhatIsAllowed) {
  EXPECT_NE(error_of(json::parse(R"({"url":"https://x/janus"})")).find("'janus.url'"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"url":"http://x/janus"})")).find("janus.cameras"),
            std::string::npos);
  const auto port = error_of(
      json::parse(R"({"url":"http://x/janus","cameras":{"front":{"port":0,"mountpoint_id":1}}})"));
  EXPECT_NE(port.find("janus.cameras.front.port"), std::string::npos);
  EXPECT_NE(port.find("1 to 65535"), std::string::npos);
  const auto dup = error_of(json::parse(
      R"({"url":"http://x/janus","cameras":{"a":{"port":5004,"mountpoint_id":1},"b":{"port":5004,"mountpoint_id":2}}})"));
  EXPECT_NE(dup.find("another camera"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"bogus":1})")).find("unknown key"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"url":"http://x/janus","cameras":{"front":{"port":5004}}})"))
                .find("mountpoint_id"),
            std::string::npos);
}

TEST(JanusConfig, NeverShowsTheAdminKey) {
  JanusConfig c;
  c.admin_key = "secret";
  EXPECT_EQ(scorpion::server::janus::janus_section_json(c)["admin_key"], "(set)");
}
