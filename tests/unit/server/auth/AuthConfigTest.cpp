#include "server/auth/AuthConfig.hpp"

#include <gtest/gtest.h>

#include "server/ServerConfig.hpp"

using nlohmann::json;
using scorpion::server::apply_config_json;
using scorpion::server::ServerConfig;

TEST(AuthConfig, ShippedDefaultsRequireALogin) {
  const ServerConfig cfg;
  EXPECT_TRUE(cfg.auth.required);
  EXPECT_FALSE(cfg.auth.anonymous_observers);
  EXPECT_EQ(cfg.auth.lease_timeout_s, 30);
  const auto j = scorpion::server::config_json(cfg);
  EXPECT_EQ(j["auth"]["required"], true);
  EXPECT_EQ(j["pilot"]["lease_timeout_s"], 30);
  EXPECT_NE(scorpion::server::config_reference().find("auth.anonymous_observers"),
            std::string::npos);
}

TEST(AuthConfig, KeysAreCheckedByName) {
  ServerConfig cfg;
  apply_config_json(json::parse(R"({"auth": {"required": false, "anonymous_observers": true,
      "accounts_file": "/tmp/a.json", "session_ttl_s": 600}, "pilot": {"lease_timeout_s": 5}})"),
                    cfg, "test");
  EXPECT_FALSE(cfg.auth.required);
  EXPECT_TRUE(cfg.auth.anonymous_observers);
  EXPECT_EQ(cfg.auth.accounts_file, "/tmp/a.json");
  EXPECT_EQ(cfg.auth.session_ttl_s, 600);
  EXPECT_EQ(cfg.auth.lease_timeout_s, 5);
  for (const auto& [text, key] : std::vector<std::pair<const char*, const char*>>{
           {R"({"auth": {"required": "yes"}})", "auth.required"},
           {R"({"auth": {"accounts_file": ""}})", "auth.accounts_file"},
           {R"({"auth": {"session_ttl_s": 1}})", "auth.session_ttl_s"},
           {R"({"auth": {"passwords": 1}})", "auth.passwords"},
           {R"({"auth": 3})", "auth"},
           {R"({"pilot": {"lease_timeout_s": 0}})", "pilot.lease_timeout_s"}}) {
    try {
      apply_config_json(json::parse(text), cfg, "test");
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + key + "'"), std::string::npos)
          << e.what();
    }
  }
}
