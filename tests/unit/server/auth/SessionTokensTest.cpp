#include "server/auth/SessionTokens.hpp"

#include <gtest/gtest.h>

#include <set>

#include "vehicle/core/ManualClock.hpp"

using scorpion::server::auth::Role;
using scorpion::server::auth::SessionTokens;
using scorpion::vehicle::core::ManualClock;

TEST(SessionTokens, RandomTokensThatExpireOnTheClock) {
  ManualClock clock(1'000'000'000);
  SessionTokens t(clock, 60);
  const auto a = t.issue("alice", Role::kPilot);
  EXPECT_EQ(a.token.size(), 64U);
  std::set<std::string> seen{a.token};
  for (int i = 0; i < 50; ++i)
    EXPECT_TRUE(seen.insert(t.issue("bob", Role::kObserver).token).second);
  ASSERT_TRUE(t.find(a.token));
  EXPECT_EQ(t.find(a.token)->role, Role::kPilot);
  EXPECT_EQ(t.find(a.token)->name, "alice");
  EXPECT_FALSE(t.find(""));
  EXPECT_FALSE(t.find(a.token.substr(1) + "0"));
  clock.advance_ns(59'999'999'999);
  EXPECT_TRUE(t.find(a.token));
  clock.advance_ns(1);
  EXPECT_FALSE(t.find(a.token)) << "expired at exactly the ttl";
}

TEST(SessionTokens, RevokedOneByOneOrByAccountAndBounded) {
  ManualClock clock;
  SessionTokens t(clock, 3600, 4);
  const auto a = t.issue("alice", Role::kPilot);
  const auto b = t.issue("bob", Role::kObserver);
  const auto b2 = t.issue("bob", Role::kObserver);
  EXPECT_TRUE(t.revoke(a.token));
  EXPECT_FALSE(t.revoke(a.token));
  EXPECT_FALSE(t.find(a.token));
  EXPECT_EQ(t.revoke_account("bob"), 2U);
  EXPECT_FALSE(t.find(b2.token));
  std::vector<std::string> tokens;
  for (int i = 0; i < 6; ++i) tokens.push_back(t.issue("c", Role::kScript).token);
  EXPECT_EQ(t.size(), 4U);
  EXPECT_FALSE(t.find(tokens[0])) << "the oldest went first";
  EXPECT_TRUE(t.find(tokens[5]));
  (void)b;
}
