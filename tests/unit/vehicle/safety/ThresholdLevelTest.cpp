// ThresholdLevel: levels entered after the hold, left at once past the hysteresis, both ways up.
#include <gtest/gtest.h>

#include "vehicle/safety/ThresholdLevel.hpp"

using scorpion::vehicle::safety::Level;
using scorpion::vehicle::safety::ThresholdLevel;

TEST(ThresholdLevel, EntersAfterTheHoldAndLeavesPastTheHysteresis) {
  ThresholdLevel t(true, 45, 55, 2, 1'000'000'000);
  EXPECT_EQ(t.update(44.9, 0), Level::kNone);
  EXPECT_EQ(t.update(46, 100), Level::kNone);          // past warn, hold not over
  EXPECT_EQ(t.update(46, 999'999'999), Level::kNone);  // still within the hold
  EXPECT_EQ(t.update(46, 1'000'000'100), Level::kWarning);
  EXPECT_EQ(t.update(44, 1'100'000'000), Level::kWarning);  // inside the 2 C band
  EXPECT_EQ(t.update(42.9, 1'200'000'000), Level::kNone);   // below 43: back at once
}

TEST(ThresholdLevel, ABriefExcursionShorterThanTheHoldRaisesNothing) {
  ThresholdLevel t(false, 10.8, 10.3, 0.3, 2'000'000'000);
  EXPECT_EQ(t.update(10.0, 0), Level::kNone);
  EXPECT_EQ(t.update(10.0, 1'900'000'000), Level::kNone);
  EXPECT_EQ(t.update(11.5, 1'950'000'000), Level::kNone);  // the sag is over
  EXPECT_EQ(t.update(10.0, 2'000'000'000), Level::kNone);  // a new hold starts
  EXPECT_EQ(t.update(10.0, 4'000'000'000), Level::kCritical);
  EXPECT_EQ(t.update(10.5, 4'100'000'000), Level::kCritical);  // 10.5 < 10.3 + 0.3
  EXPECT_EQ(t.update(10.7, 4'200'000'000), Level::kWarning);   // out of critical, still low
  EXPECT_EQ(t.update(11.2, 4'300'000'000), Level::kNone);
}

TEST(ThresholdLevel, EscalatesFromWarningToCritical) {
  ThresholdLevel t(true, 3000, 10000, 500, 0);
  EXPECT_EQ(t.update(4000, 0), Level::kWarning);
  EXPECT_EQ(t.update(12000, 1), Level::kCritical);
  EXPECT_EQ(t.update(9700, 2), Level::kCritical);
  EXPECT_EQ(t.update(9000, 3), Level::kWarning);
}
