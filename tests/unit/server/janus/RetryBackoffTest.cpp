#include "server/janus/RetryBackoff.hpp"

#include <gtest/gtest.h>

using scorpion::server::janus::RetryBackoff;

TEST(RetryBackoff, DoublesUpToTheMaximumAndStartsOverAfterASuccess) {
  RetryBackoff b(500, 3000);
  EXPECT_TRUE(b.due(0));
  EXPECT_EQ(b.failed(0), 500);
  EXPECT_FALSE(b.due(499));
  EXPECT_TRUE(b.due(500));
  EXPECT_EQ(b.failed(500), 1000);
  EXPECT_EQ(b.failed(1500), 2000);
  EXPECT_EQ(b.failed(3500), 3000);
  EXPECT_EQ(b.failed(6500), 3000);
  EXPECT_EQ(b.next_at(), 9500);
  b.succeeded();
  EXPECT_EQ(b.failed(10000), 500);
}
