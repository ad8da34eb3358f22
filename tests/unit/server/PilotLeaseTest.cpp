#include <gtest/gtest.h>

#include "server/PilotLease.hpp"

using scorpion::server::PilotLease;

TEST(PilotLease, OneHolderAtATimeAndTheRefusalNamesIt) {
  PilotLease l(500'000'000);
  EXPECT_FALSE(l.acquire_ws(1, "alice", 0, 0));
  EXPECT_FALSE(l.acquire_ws(1, "alice", 0, 0));  // the holder asking again is fine
  const auto e = l.acquire_ws(2, "bob", 0, 0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, "pilot_taken");
  EXPECT_NE(e->message.find("alice"), std::string::npos);
  std::string token;
  EXPECT_TRUE(l.acquire_rest("script", 0, 0, token));
  EXPECT_FALSE(l.release_ws(2));
  EXPECT_TRUE(l.release_ws(1));
  EXPECT_FALSE(l.held());
}

TEST(PilotLease, RestTokensAreCheckedAndExpireWithStaleInput) {
  PilotLease l(500'000'000);
  std::string token;
  ASSERT_FALSE(l.acquire_rest("script", 1'000, 0, token));
  EXPECT_EQ(token.size(), 32U);
  EXPECT_FALSE(l.check_token(token));
  EXPECT_EQ(l.check_token("wrong")->code, "pilot_taken");
  l.input_received(400'000'000);
  EXPECT_FALSE(l.expire_rest(800'000'000));
  EXPECT_TRUE(l.expire_rest(900'000'001));
  EXPECT_EQ(l.check_token(token)->code, "bad_token");
}

TEST(PilotLease, WebSocketHoldersDoNotExpireOnTime) {
  PilotLease l(500'000'000);
  ASSERT_FALSE(l.acquire_ws(3, "console", 0, 0));
  EXPECT_FALSE(l.expire_rest(10'000'000'000));
  EXPECT_TRUE(l.held_by_session(3));
  EXPECT_EQ(l.info().via, "ws");
}
