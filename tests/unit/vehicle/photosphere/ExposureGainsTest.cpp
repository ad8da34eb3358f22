#include "vehicle/photosphere/ExposureGains.hpp"

#include <gtest/gtest.h>

namespace scorpion::vehicle::photosphere {
namespace {

TEST(ExposureGains, BringsABrighterFrameDownAndADarkerUp) {
  // Three frames in a row; the middle one is 20 % brighter in every channel.
  const std::vector<Overlap> overlaps{
      {0, 1, 5000, {100, 110, 120}, {120, 132, 144}},
      {1, 2, 5000, {120, 132, 144}, {100, 110, 120}},
  };
  const auto g = ExposureGains().solve(3, overlaps);
  ASSERT_EQ(g.size(), 3U);
  for (std::size_t c = 0; c < 3; ++c) {
    // After the gains, the overlaps agree to within a few percent and nobody is far from 1.
    EXPECT_NEAR(g[1][c] * 1.2 / g[0][c], 1.0, 0.05);
    EXPECT_NEAR(g[1][c] * 1.2 / g[2][c], 1.0, 0.05);
    EXPECT_LT(g[1][c], 1.0);
    EXPECT_GT(g[0][c], 0.95);
  }
}

TEST(ExposureGains, OneGainPerChannel) {
  // A white-balance swing: blue brighter in frame 1, red the same.
  const std::vector<Overlap> overlaps{{0, 1, 8000, {100, 100, 100}, {130, 100, 100}}};
  const auto g = ExposureGains().solve(2, overlaps);
  EXPECT_NEAR(g[1][0] * 130 / (g[0][0] * 100), 1.0, 0.05);
  EXPECT_NEAR(g[0][2], 1.0, 1e-9);
  EXPECT_NEAR(g[1][2], 1.0, 1e-9);
}

TEST(ExposureGains, AFrameThatOverlapsNothingKeepsItsExposure) {
  const auto g =
      ExposureGains().solve(3, {{0, 1, 100, {50, 50, 50}, {60, 60, 60}}, {0, 7, 1, {}, {}}});
  EXPECT_DOUBLE_EQ(g[2][1], 1.0);
}

}  // namespace
}  // namespace scorpion::vehicle::photosphere
