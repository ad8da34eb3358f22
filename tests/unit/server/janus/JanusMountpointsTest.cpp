#include "server/janus/JanusMountpoints.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

using nlohmann::json;
using scorpion::server::janus::JanusConfig;
using scorpion::server::janus::JanusMountpoints;
using scorpion::server::janus::JanusTransport;

namespace {

constexpr std::int64_t kMs = 1'000'000;

// Plays Janus's HTTP API in memory: sessions, one streaming handle, mountpoints with viewers.
class FakeJanus : public JanusTransport {
 public:
  bool down = false;
  std::map<std::uint64_t, int> mountpoints;  // id -> viewers
  std::set<std::uint64_t> sessions;
  int requests = 0;

  Result post(const std::string& path, const json& body) override {
    ++requests;
    if (down) return {false, "", "cannot connect to http://fake/janus: Connection refused"};
    const std::string kind = body.value("janus", "");
    if (path.empty() && kind == "create") {
      sessions.insert(next_);
      return ok({{"janus", "success"}, {"data", {{"id", next_++}}}});
    }
    const auto session = std::stoull(path.substr(1));
    if (sessions.count(session) == 0) {
      return ok({{"janus", "error"}, {"error", {{"code", 458}, {"reason", "No such session"}}}});
    }
    if (kind == "attach") return ok({{"janus", "success"}, {"data", {{"id", 77}}}});
    if (kind == "destroy") {
      sessions.erase(session);
      return ok({{"janus", "success"}});
    }
    const auto& b = body["body"];
    const std::string req = b.value("request", "");
    const auto id = b.value("id", std::uint64_t{0});
    if (req == "create") {
      if (mountpoints.count(id) != 0) return plugin_error(456, "already exists");
      mountpoints[id] = 0;
      ++created;
      return plugin({{"streaming", "created"}});
    }
    if (mountpoints.count(id) == 0) return plugin_error(455, "No such mountpoint");
    if (req == "destroy") {
      mountpoints.erase(id);
      ++destroyed;
      return plugin({{"streaming", "destroyed"}});
    }
    return plugin(
        {{"info", {{"id", id}, {"viewers", mountpoints[id]}, {"media", {{{"age_ms", 20}}}}}}});
  }
  [[nodiscard]] std::string where() const override { return "http://fake/janus"; }
  int created = 0;
  int destroyed = 0;

 private:
  static Result ok(const json& j) { return {true, j.dump(), ""}; }
  static Result plugin(const json& data) {
    return ok({{"janus", "success"}, {"plugindata", {{"data", data}}}});
  }
  static Result plugin_error(int code, const std::string& why) {
    return plugin({{"error_code", code}, {"error", why}});
  }
  std::uint64_t next_ = 1000;
};

JanusConfig config() {
  JanusConfig c;
  c.url = "http://fake/janus";
  c.retry_max_s = 4;
  c.cameras = {{"front", 5004, 1}, {"wide", 5006, 2}};
  return c;
}

}  // namespace

TEST(JanusMountpoints, CreatesAMountpointPerCameraAndDestroysThemAtShutdown) {
  FakeJanus janus;
  JanusMountpoints m(janus, config(), nullptr);
  m.step(0);
  const auto st = m.status();
  EXPECT_EQ(st.state, "up");
  EXPECT_EQ(janus.mountpoints.size(), 2U);
  ASSERT_EQ(st.mounts.size(), 2U);
  EXPECT_TRUE(st.mounts[0].created);
  EXPECT_DOUBLE_EQ(st.mounts[0].media_age_ms, 20);
  m.shutdown();
  EXPECT_TRUE(janus.mountpoints.empty());
  EXPECT_TRUE(janus.sessions.empty());
}

TEST(JanusMountpoints, ReplacesAMountpointAnEarlierRunLeftBehind) {
  FakeJanus janus;
  janus.mountpoints[1] = 0;
  JanusMountpoints m(janus, config(), nullptr);
  m.step(0);
  EXPECT_EQ(janus.destroyed, 1);
  EXPECT_EQ(janus.created, 2);
  EXPECT_TRUE(m.status().mounts[0].created);
}

TEST(JanusMountpoints, AViewerJoiningAsksThatCameraForAKeyframe) {
  FakeJanus janus;
  std::vector<std::string> asked;
  JanusMountpoints m(
      janus, config(), [&](const std::string& c) { asked.push_back(c); }, 500 * kMs);
  m.step(0);
  EXPECT_TRUE(asked.empty());
  janus.mountpoints[2] = 1;
  m.step(100 * kMs);  // not due yet: polls every 0.5 s
  EXPECT_TRUE(asked.empty());
  m.step(500 * kMs);
  ASSERT_EQ(asked, std::vector<std::string>{"wide"});
  m.step(1000 * kMs);  // the same viewer: nothing more
  EXPECT_EQ(asked.size(), 1U);
  janus.mountpoints[2] = 0;
  m.step(1500 * kMs);
  janus.mountpoints[2] = 1;
  m.step(2000 * kMs);
  EXPECT_EQ(asked.size(), 2U);
  EXPECT_EQ(m.status().mounts[1].viewer_joins, 2U);
}

TEST(JanusMountpoints, JanusDownSaysWhyAndRetriesWithABackOff) {
  FakeJanus janus;
  janus.down = true;
  JanusMountpoints m(janus, config(), nullptr);
  m.step(0);
  auto st = m.status();
  EXPECT_EQ(st.state, "down");
  EXPECT_NE(st.error.find("Connection refused"), std::string::npos);
  EXPECT_NE(st.error.find("0.5 s"), std::string::npos);
  const int before = janus.requests;
  m.step(400 * kMs);  // inside the back-off: no request
  EXPECT_EQ(janus.requests, before);
  m.step(500 * kMs);  // tried again, fails again: 1 s now
  EXPECT_EQ(janus.requests, before + 1);
  EXPECT_NE(m.status().error.find("1.0 s"), std::string::npos);
  janus.down = false;
  m.step(1400 * kMs);
  EXPECT_EQ(m.status().state, "down");
  m.step(1500 * kMs);
  st = m.status();
  EXPECT_EQ(st.state, "up");
  EXPECT_TRUE(st.error.empty());
  EXPECT_EQ(janus.mountpoints.size(), 2U);
}

TEST(JanusMountpoints, AJanusRestartIsNoticedAndTheMountpointsComeBack) {
  FakeJanus janus;
  JanusMountpoints m(janus, config(), nullptr, 500 * kMs);
  m.step(0);
  janus.sessions.clear();  // Janus restarted: sessions and mountpoints gone
  janus.mountpoints.clear();
  m.step(500 * kMs);
  EXPECT_EQ(m.status().state, "down");
  EXPECT_NE(m.status().error.find("No such session"), std::string::npos);
  m.step(1000 * kMs);
  EXPECT_EQ(m.status().state, "up");
  EXPECT_EQ(janus.mountpoints.size(), 2U);
}

TEST(JanusMountpoints, AMountpointDestroyedBehindItsBackIsMadeAgain) {
  FakeJanus janus;
  JanusMountpoints m(janus, config(), nullptr, 500 * kMs);
  m.step(0);
  janus.mountpoints.erase(1);
  m.step(500 * kMs);
  EXPECT_FALSE(m.status().mounts[0].created);
  EXPECT_EQ(m.status().state, "up");
  m.step(1000 * kMs);
  EXPECT_TRUE(m.status().mounts[0].created);
  EXPECT_EQ(janus.mountpoints.count(1), 1U);
}
