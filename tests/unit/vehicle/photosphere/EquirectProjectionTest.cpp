#include "vehicle/photosphere/EquirectProjection.hpp"

#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

namespace scorpion::vehicle::photosphere {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(EquirectProjection, NorthInTheMiddleUpAtTheTop) {
  const EquirectProjection p(2048);
  EXPECT_EQ(p.height(), 1024);
  EXPECT_NEAR(p.heading_of(1023.5), 0, 1e-12);
  EXPECT_NEAR(p.heading_of(-0.5), -kPi, 1e-12);
  EXPECT_NEAR(p.elevation_of(-0.5), kPi / 2, 1e-12);
  EXPECT_NEAR(p.elevation_of(511.5), 0, 1e-12);
  // East is to the right of north.
  EXPECT_GT(p.col_of(kPi / 2), p.col_of(0));
}

TEST(EquirectProjection, DirectionsGoRoundAndBack) {
  for (const double h : {-3.0, -1.0, 0.0, 0.5, 2.9}) {
    for (const double e : {-1.2, -0.3, 0.0, 0.7}) {
      const auto d = EquirectProjection::direction(h, e);
      EXPECT_NEAR(d.norm(), 1, 1e-12);
      EXPECT_NEAR(EquirectProjection::heading(d), h, 1e-12);
      EXPECT_NEAR(EquirectProjection::elevation(d), e, 1e-12);
    }
  }
  // Down in NED is negative elevation.
  EXPECT_NEAR(EquirectProjection::elevation({0, 0, 1}), -kPi / 2, 1e-12);
  EXPECT_NEAR(EquirectProjection::wrap(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(EquirectProjection::wrap(-7 * kPi / 2), kPi / 2, 1e-12);
}

TEST(EquirectProjection, RefusesAnOddOrTinyWidth) {
  EXPECT_THROW(EquirectProjection(1001), std::invalid_argument);
  EXPECT_THROW(EquirectProjection(8), std::invalid_argument);
}

}  // namespace
}  // namespace scorpion::vehicle::photosphere
