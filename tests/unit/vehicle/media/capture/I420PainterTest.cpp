// The overlay painter draws the class colour on the box's edge only.
#include "vehicle/media/capture/I420Painter.hpp"

#include <gtest/gtest.h>

#include "tests/unit/vehicle/media/TestI420Frame.hpp"

using namespace scorpion::vehicle::media::capture;
using namespace scorpion::vehicle::image;

using Frame = scorpion::test::TestI420Frame;

TEST(I420Painter, DrawsTheClassColourOnTheBoxEdgeOnly) {
  Frame f(640, 360, 16);
  Detection d;
  d.cls = "bottle";  // green
  d.bbox_px = {100, 100, 200, 160};
  I420Painter::draw(f.view(), {d});
  const auto v = f.view();
  const auto y_edge = v.y[100 * v.stride_y + 150];
  const auto y_inside = v.y[130 * v.stride_y + 150];
  EXPECT_GT(y_edge, 120);  // green is bright in luma
  EXPECT_EQ(y_inside, 16);
  EXPECT_LT(v.u[50 * v.stride_u + 75], 100);  // green: low U and V
  EXPECT_LT(v.v[50 * v.stride_v + 75], 100);
}

TEST(I420Painter, TheLabelSaysTheDistanceWhenItIsKnown) {
  Detection d;
  d.cls = "marker_red_T";
  EXPECT_EQ(I420Painter::label(d), "marker_red_T");
  d.distance_m = 2.44F;
  EXPECT_EQ(I420Painter::label(d), "marker_red_T 2.4 m");
}
