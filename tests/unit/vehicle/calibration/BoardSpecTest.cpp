#include "vehicle/calibration/BoardSpec.hpp"

#include <gtest/gtest.h>

namespace scorpion::vehicle::calibration {
namespace {

TEST(BoardSpec, ParsesInnerCornersAndSquare) {
  std::string error;
  const auto b = BoardSpec::parse("9x6", 0.025, error);
  ASSERT_TRUE(b.has_value()) << error;
  EXPECT_EQ(b->inner_cols, 9);
  EXPECT_EQ(b->inner_rows, 6);
  const auto p = b->object_points();
  ASSERT_EQ(p.size(), 54u);
  EXPECT_FLOAT_EQ(p[1].x, 0.025f);  // along a row first
  EXPECT_FLOAT_EQ(p[9].y, 0.025f);  // then the next row
  EXPECT_FLOAT_EQ(p[53].x, 0.2f);
}

TEST(BoardSpec, RefusesWhatCannotBeABoardNamingWhy) {
  std::string error;
  EXPECT_FALSE(BoardSpec::parse("9by6", 0.025, error));
  EXPECT_NE(error.find("COLSxROWS"), std::string::npos);
  EXPECT_FALSE(BoardSpec::parse("7x7", 0.025, error));
  EXPECT_NE(error.find("different"), std::string::npos);
  EXPECT_FALSE(BoardSpec::parse("9x6", 25, error));  // millimetres by mistake
  EXPECT_NE(error.find("metres"), std::string::npos);
  EXPECT_FALSE(BoardSpec::parse("1x6", 0.025, error));
  EXPECT_FALSE(BoardSpec::parse("9x", 0.025, error));
}

}  // namespace
}  // namespace scorpion::vehicle::calibration
