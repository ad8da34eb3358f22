// The detection log's rows: every field a detection has, quoting only where CSV needs it.
#include <gtest/gtest.h>

#include "server/recording/DetectionCsv.hpp"

using scorpion::server::recording::DetectionCsv;
using scorpion::vehicle::image::Detection;
using scorpion::vehicle::image::FrameInfo;

namespace {

FrameInfo frame() {
  FrameInfo f;
  f.seq = 42;
  f.t_capture_mono_ns = 1'234'567'890;
  f.t_capture_utc_us = 1'765'527'300'000'001;
  return f;
}

}  // namespace

TEST(DetectionCsv, HeaderNamesEveryColumnOnce) {
  const auto h = DetectionCsv::header();
  EXPECT_EQ(h.back(), '\n');
  EXPECT_EQ(std::count(h.begin(), h.end(), ','), 17);
  EXPECT_EQ(h.rfind("t_utc_us,t_mono_ns,camera,seq,detector,class,score,", 0), 0u);
}

TEST(DetectionCsv, OneRowPerDetectionWithPointsCompactly) {
  Detection marker;
  marker.detector = "markers";
  marker.cls = "marker_red_T";
  marker.id = 3;
  marker.track_id = 17;
  marker.bbox_px = {10.04F, 20.06F, 30.5F, 40.0F};
  marker.score = 0.87654F;
  marker.distance_m = 2.345F;  // estimated from its known size
  marker.distance_sigma_m = 0.0712F;
  marker.keypoints = {{{20.0F, 30.0F}}, {{25.25F, 22.0F}}};
  Detection pipe;
  pipe.detector = "truth";
  pipe.cls = "pipe";
  pipe.distance_m = 4.5F;
  pipe.endpoints_px = std::array<float, 4>{-5.0F, 1.0F, 700.0F, 300.0F};
  Detection crack;
  crack.detector = "cracks";
  crack.cls = "crack";
  crack.polyline = {{{1, 2}}, {{3, 4}}, {{5, 6}}};
  std::string out;
  DetectionCsv::append_rows(out, "front", frame(), {marker, pipe, crack});
  EXPECT_EQ(
      out,
      "1765527300000001,1234567890,front,42,markers,marker_red_T,0.8765,10.0,20.1,30.5,"
      "40.0,17,3,2.345,0.071,20.0:30.0 25.2:22.0,,\n"
      "1765527300000001,1234567890,front,42,truth,pipe,1.0000,0.0,0.0,0.0,0.0,0,0,4.500,0.000,,,"
      "-5.0:1.0 700.0:300.0\n"
      "1765527300000001,1234567890,front,42,cracks,crack,1.0000,0.0,0.0,0.0,0.0,0,0,0.000,0.000,,"
      "1.0:2.0 3.0:4.0 5.0:6.0,\n");
}

TEST(DetectionCsv, AnEmptyFrameWritesNothing) {
  std::string out;
  DetectionCsv::append_rows(out, "front", frame(), {});
  EXPECT_EQ(out, "");
}

TEST(DetectionCsv, AClassNameWithACommaOrAQuoteIsQuoted) {
  Detection d;
  d.detector = "yolo";
  d.cls = "fish, \"big\"";
  std::string out;
  DetectionCsv::append_rows(out, "front", frame(), {d});
  EXPECT_NE(out.find(",yolo,\"fish, \"\"big\"\"\",1.0000,"), std::string::npos) << out;
  std::string plain;
  DetectionCsv::append_field(plain, "jellyfish");
  EXPECT_EQ(plain, "jellyfish");
}
