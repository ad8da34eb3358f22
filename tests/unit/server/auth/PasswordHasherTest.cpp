#include "server/auth/PasswordHasher.hpp"

#include <gtest/gtest.h>

using scorpion::server::auth::PasswordHasher;

TEST(PasswordHasher, SaltedArgon2idThatVerifiesOnlyTheRightPassword) {
  const PasswordHasher h(PasswordHasher::minimal_cost());
  const auto a = h.hash("correct horse");
  const auto b = h.hash("correct horse");
  EXPECT_EQ(a.rfind("$argon2id$", 0), 0U) << a;
  EXPECT_NE(a, b) << "a salt of its own per hash";
  EXPECT_TRUE(PasswordHasher::verify(a, "correct horse"));
  EXPECT_TRUE(PasswordHasher::verify(b, "correct horse"));
  EXPECT_FALSE(PasswordHasher::verify(a, "correct horsE"));
  EXPECT_FALSE(PasswordHasher::verify(a, ""));
  EXPECT_FALSE(PasswordHasher::verify("", "correct horse"));
  EXPECT_FALSE(PasswordHasher::verify("$argon2id$garbage", "correct horse"));
}

TEST(PasswordHasher, TheDefaultCostIsInTheHash) {
  const PasswordHasher h;
  const auto s = h.hash("pw");
  // m in KiB, t passes: what the documentation and the benchmark name.
  EXPECT_NE(s.find("m=32768,t=2"), std::string::npos) << s;
  EXPECT_TRUE(PasswordHasher::verify(s, "pw"));
}
