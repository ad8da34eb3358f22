#include "server/janus/JanusApi.hpp"

#include <gtest/gtest.h>

using scorpion::server::janus::JanusApi;
using scorpion::server::janus::JanusConfig;

TEST(JanusApi, AMountpointIsH264Pt96OnTheCamerasPort) {
  const auto j = JanusApi::create_mountpoint("t1", JanusConfig::Camera{"front", 5004, 7}, "");
  EXPECT_EQ(j["janus"], "message");
  EXPECT_EQ(j["transaction"], "t1");
  const auto& b = j["body"];
  EXPECT_EQ(b["request"], "create");
  EXPECT_EQ(b["type"], "rtp");
  EXPECT_EQ(b["id"], 7);
  EXPECT_FALSE(b.contains("admin_key"));
  ASSERT_EQ(b["media"].size(), 1U);
  const auto& m = b["media"][0];
  EXPECT_EQ(m["type"], "video");
  EXPECT_EQ(m["port"], 5004);
  EXPECT_EQ(m["pt"], 96);
  EXPECT_EQ(m["codec"], "h264");
  EXPECT_EQ(m["fmtp"], "profile-level-id=42e01f;packetization-mode=1");
  EXPECT_EQ(m["bufferkf"], true);
  EXPECT_FALSE(m.contains("rtcpport"));  // no RTCP port configured: no feedback asked for
  EXPECT_EQ(JanusApi::destroy_mountpoint("t2", 7, "k")["body"]["admin_key"], "k");
}

TEST(JanusApi, AMountpointWithAnRtcpPortAsksJanusForKeyframeFeedback) {
  const auto j = JanusApi::create_mountpoint("t1", JanusConfig::Camera{"front", 5004, 7, 5005}, "");
  EXPECT_EQ(j["body"]["media"][0]["rtcpport"], 5005);
}

TEST(JanusApi, ReadsSuccessIdsAndBothKindsOfError) {
  auto r = JanusApi::parse(R"({"janus":"success","transaction":"a","data":{"id":42}})");
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.id, 42U);
  r = JanusApi::parse(R"({"janus":"error","error":{"code":458,"reason":"No such session"}})");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error_code, 458);
  EXPECT_EQ(r.error, "No such session");
  r = JanusApi::parse(
      R"({"janus":"success","plugindata":{"plugin":"janus.plugin.streaming","data":{"streaming":"event","error_code":456,"error":"A stream with the provided ID already exists"}}})");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error_code, JanusApi::kMountpointExists);
  r = JanusApi::parse("<html>not janus</html>");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("/janus"), std::string::npos);
}

TEST(JanusApi, ReadsViewersAndTheAgeOfTheLastPacket) {
  const auto r = JanusApi::parse(
      R"({"janus":"success","plugindata":{"data":{"streaming":"info","info":{"id":1,"viewers":3,"media":[{"type":"video","age_ms":12}]}}}})");
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(JanusApi::viewers(r.plugin), 3);
  EXPECT_DOUBLE_EQ(JanusApi::media_age_ms(r.plugin), 12);
  EXPECT_DOUBLE_EQ(JanusApi::media_age_ms(nlohmann::json::object()), -1);
}
