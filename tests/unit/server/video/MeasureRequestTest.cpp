#include "server/video/MeasureRequest.hpp"

#include <gtest/gtest.h>

#include <string>

namespace scorpion::server::video {
namespace {

std::string body(const std::string& ref, const std::string& targets,
                 const std::string& extra = "") {
  return R"({"camera":"front","ref":)" + ref + R"(,"targets":)" + targets + extra + "}";
}
const std::string kRef = R"({"points":[[10,20],[110.5,20]],"length_m":0.3})";
const std::string kTargets = R"([[[1,2],[3,4]],[[5,6],[7,8]]])";

TEST(MeasureRequest, ReadsEveryField) {
  proto::FieldError e;
  const auto r = MeasureRequest::parse(body(kRef, kTargets, R"(,"refine":false)"), e);
  ASSERT_TRUE(r) << e.message;
  EXPECT_EQ(r->camera, "front");
  EXPECT_DOUBLE_EQ(r->reference.second.x(), 110.5);
  EXPECT_DOUBLE_EQ(r->reference_length_m, 0.3);
  ASSERT_EQ(r->targets.size(), 2U);
  EXPECT_DOUBLE_EQ(r->targets[1].second.y(), 8);
  EXPECT_FALSE(r->refine);
  EXPECT_FALSE(r->frame_seq);  // the newest frame unless one is named
  EXPECT_TRUE(MeasureRequest::parse(body(kRef, kTargets), e)->refine);  // refines by default
  const auto frozen = MeasureRequest::parse(body(kRef, kTargets, R"(,"frame_seq":4711)"), e);
  ASSERT_TRUE(frozen) << e.message;
  EXPECT_EQ(frozen->frame_seq, 4711U);
}

struct Bad {
  std::string body, field, code;
};

TEST(MeasureRequest, NamesTheBadField) {
  const Bad cases[] = {
      {"not json", "", "bad_json"},
      {"[1]", "", "bad_json"},
      {R"({"ref":)" + kRef + R"(,"targets":)" + kTargets + "}", "camera", "missing_field"},
      {body("3", kTargets), "ref", "bad_type"},
      {body(R"({"points":[[1,2],[3,4]]})", kTargets), "ref.length_m", "missing_field"},
      {body(R"({"points":[[1,2],[3,4]],"length_m":0})", kTargets), "ref.length_m", "out_of_range"},
      {body(R"({"points":[[1,2]],"length_m":1})", kTargets), "ref.points", "bad_type"},
      {body(R"({"points":[[1,2],[3]],"length_m":1})", kTargets), "ref.points[1]", "bad_type"},
      {body(R"({"points":[[1,2],[3,1e9]],"length_m":1})", kTargets), "ref.points[1]",
       "out_of_range"},
      {body(R"({"points":[[100,100],[101,103]],"length_m":1})", kTargets), "ref.points",
       "bad_value"},
      {body(kRef, "[]"), "targets", "missing_field"},
      {body(kRef, R"([[[1,2],[3,4]],[[1,2]]])"), "targets[1]", "bad_type"},
      {body(kRef, R"([[[1,2],[3,"x"]]])"), "targets[0][1]", "bad_type"},
      {body(kRef, kTargets, R"(,"refine":1)"), "refine", "bad_type"},
      {body(kRef, kTargets, R"(,"frame_seq":0)"), "frame_seq", "out_of_range"},
      {body(kRef, kTargets, R"(,"frame_seq":2.5)"), "frame_seq", "bad_type"},
      {body(kRef, kTargets, R"(,"frame_seq":"12")"), "frame_seq", "bad_type"},
  };
  for (const auto& c : cases) {
    proto::FieldError e;
    EXPECT_FALSE(MeasureRequest::parse(c.body, e)) << c.body;
    EXPECT_EQ(e.field, c.field) << c.body << ": " << e.message;
    EXPECT_EQ(e.code, c.code) << c.body << ": " << e.message;
    EXPECT_NE(e.message.find(c.field), std::string::npos) << e.message;
  }
}

TEST(MeasureRequest, RefusesTooManyTargets) {
  std::string many = "[";
  for (std::size_t i = 0; i <= MeasureRequest::kMaxTargets; ++i) {
    many += std::string(i ? "," : "") + "[[1,2],[3,4]]";
  }
  proto::FieldError e;
  EXPECT_FALSE(MeasureRequest::parse(body(kRef, many + "]"), e));
  EXPECT_EQ(e.field, "targets");
}

}  // namespace
}  // namespace scorpion::server::video
