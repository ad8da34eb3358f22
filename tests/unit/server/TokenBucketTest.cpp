#include <gtest/gtest.h>

#include "server/TokenBucket.hpp"

using scorpion::server::TokenBucket;

namespace {
constexpr std::int64_t kMs = 1'000'000;
}

TEST(TokenBucket, StartsFullSoTheFirstBurstPasses) {
  TokenBucket b(100, 20);
  int passed = 0;
  for (int i = 0; i < 30; ++i) passed += b.take(0) ? 1 : 0;
  EXPECT_EQ(passed, 20);
  EXPECT_FALSE(b.take(0));
}

TEST(TokenBucket, RefillsAtTheRateUpToTheBurst) {
  TokenBucket b(100, 20);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(b.take(0));
  EXPECT_FALSE(b.take(5 * kMs)) << "half a token after 5 ms at 100/s";
  EXPECT_TRUE(b.take(10 * kMs)) << "one token after 10 ms";
  EXPECT_FALSE(b.take(10 * kMs));
  EXPECT_DOUBLE_EQ(b.tokens(10 * kMs + 10'000 * kMs), 20.0) << "never more than the burst";
}

TEST(TokenBucket, InputAt50HzWithCommandsPassesForever) {
  TokenBucket b(100, 200);
  // 50 Hz input plus a command every 100 ms for ten minutes of simulated time.
  for (std::int64_t t = 0; t < 600'000 * kMs; t += 20 * kMs) {
    ASSERT_TRUE(b.take(t)) << "input at " << t / kMs << " ms";
    if (t % (100 * kMs) == 0) {
      ASSERT_TRUE(b.take(t)) << "command at " << t / kMs << " ms";
    }
  }
}

TEST(TokenBucket, AFloodPassesAtTheRateOnly) {
  TokenBucket b(100, 200);
  int passed = 0;
  // 10,000 messages a second for 10 s: the burst, then 100 a second.
  for (std::int64_t t = 0; t < 10'000 * kMs; t += kMs / 10) passed += b.take(t) ? 1 : 0;
  EXPECT_NEAR(passed, 200 + 100 * 10, 2);
}

TEST(TokenBucket, AClockGoingBackRefillsNothing) {
  TokenBucket b(100, 2);
  ASSERT_TRUE(b.take(1000 * kMs));
  ASSERT_TRUE(b.take(1000 * kMs));
  EXPECT_FALSE(b.take(500 * kMs));
  EXPECT_TRUE(b.take(1010 * kMs));
}
