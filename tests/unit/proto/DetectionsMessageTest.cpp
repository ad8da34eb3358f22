#include <gtest/gtest.h>

#include <string>

#include "proto/DetectionsMessage.hpp"
#include "proto/EmbeddedDocuments.hpp"

using namespace scorpion;
using nlohmann::json;

namespace {

json detections_schema() {
  for (const auto& d : proto::embedded_documents()) {
    if (d.path == "schemas/detections.json") return json::parse(d.text);
  }
  ADD_FAILURE() << "schemas/detections.json is not embedded";
  return json::object();
}

// The part of JSON Schema (draft 7) that detections.json uses: type, const, minimum/maximum,
// minItems/maxItems, items, required, properties, additionalProperties false, local $ref.
// Returns what does not match, with the path, or "" (the integration tests run ajv on the wire).
std::string check(const json& v, const json& s, const json& root, const std::string& at) {
  if (s.contains("$ref")) {
    const std::string ref = s["$ref"];
    return check(v, root.at(json::json_pointer(ref.substr(1))), root, at);
  }
  if (s.contains("const") && v != s["const"]) return at + ": not " + s["const"].dump();
  if (s.contains("type")) {
    const std::string t = s["type"];
    const bool ok = (t == "string" && v.is_string()) || (t == "integer" && v.is_number_integer()) ||
                    (t == "number" && v.is_number()) || (t == "array" && v.is_array()) ||
                    (t == "object" && v.is_object());
    if (!ok) return at + ": not " + t + " but " + v.dump();
  }
  if (v.is_number()) {
    if (s.contains("minimum") && v.get<double>() < s["minimum"].get<double>())
      return at + ": < min";
    if (s.contains("maximum") && v.get<double>() > s["maximum"].get<double>())
      return at + ": > max";
  }
  if (v.is_array()) {
    if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>())
      return at + ": short";
    if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>()) return at + ": long";
    for (std::size_t i = 0; s.contains("items") && i < v.size(); ++i) {
      auto e = check(v[i], s["items"], root, at + "/" + std::to_string(i));
      if (!e.empty()) return e;
    }
  }
  if (v.is_object()) {
    for (const auto& r : s.value("required", json::array())) {
      if (!v.contains(r.get<std::string>())) return at + ": missing " + r.get<std::string>();
    }
    const auto props = s.value("properties", json::object());
    for (const auto& [k, x] : v.items()) {
      if (props.contains(k)) {
        auto e = check(x, props[k], root, at + "/" + k);
        if (!e.empty()) return e;
      } else if (s.value("additionalProperties", true) == false) {
        return at + ": " + k + " is not in the schema";
      }
    }
  }
  return "";
}

vehicle::image::FrameInfo frame() {
  vehicle::image::FrameInfo f;
  f.seq = 42;
  f.pts_ns = 2'000'000'000;
  f.t_capture_mono_ns = 123'456'789;
  f.t_capture_utc_us = 1'700'000'000'000'000;
  return f;
}

}  // namespace

TEST(DetectionsMessage, CarriesTheFrameAndTodaysFieldsOfEveryObject) {
  vehicle::image::Detection d;
  d.detector = "blob";
  d.cls = "ball";
  d.id = 1;
  d.bbox_px = {10, 20, 30, 40};
  d.score = 0.75F;
  const auto m = proto::detections_message("front", frame(), 640, 360, {d});
  EXPECT_EQ(m["type"], "detections");
  EXPECT_EQ(m["camera"], "front");
  EXPECT_EQ(m["seq"], 42);
  EXPECT_EQ(m["t_capture_us"], 1'700'000'000'000'000);
  EXPECT_EQ(m["t_mono_ns"], 123'456'789);
  EXPECT_EQ(m["rtp_ts"], 180'000);  // 2 s on the 90 kHz clock
  EXPECT_EQ(m["width"], 640);
  EXPECT_EQ(m["height"], 360);
  ASSERT_EQ(m["objects"].size(), 1U);
  const auto& o = m["objects"][0];
  EXPECT_EQ(o["cls"], "ball");
  EXPECT_EQ(o["id"], 1);
  EXPECT_EQ(o["bbox"], json({10.0, 20.0, 30.0, 40.0}));
  EXPECT_EQ(o["distance_m"], 0.0);
  EXPECT_EQ(o["score"], 0.75);
  EXPECT_EQ(o["detector"], "blob");
  EXPECT_EQ(o["track_id"], 0);
  // Only what the detector gave: a box has no points.
  EXPECT_FALSE(o.contains("keypoints"));
  EXPECT_FALSE(o.contains("distance_sigma_m"));
  EXPECT_FALSE(o.contains("endpoints"));
  EXPECT_FALSE(o.contains("polyline"));
  const auto schema = detections_schema();
  EXPECT_EQ(check(m, schema, schema, ""), "");
}

TEST(DetectionsMessage, PointsEndpointsAndPolylinesWhenPresentMatchTheSchema) {
  vehicle::image::Detection pipe;
  pipe.detector = "truth";
  pipe.cls = "pipe";
  pipe.id = 5;
  pipe.track_id = 9;
  pipe.distance_m = 4.5F;
  pipe.distance_sigma_m = 0.12F;  // an estimate from the pipe's known size
  pipe.endpoints_px = std::array<float, 4>{-40, 30, 700, 90};
  vehicle::image::Detection crack;
  crack.detector = "cracks";
  crack.cls = "cracked_panel";
  crack.keypoints = {{1, 2}, {3, 4}, {5, 6}};
  crack.polyline = {{10, 10}, {20, 15}, {30, 12}};
  const auto m = proto::detections_message("wide", frame(), 1280, 720, {pipe, crack});
  ASSERT_EQ(m["objects"].size(), 2U);
  EXPECT_EQ(m["objects"][0]["endpoints"], json({-40.0, 30.0, 700.0, 90.0}));
  EXPECT_EQ(m["objects"][0]["track_id"], 9);
  EXPECT_FLOAT_EQ(m["objects"][0]["distance_sigma_m"].get<float>(), 0.12F);
  EXPECT_FALSE(m["objects"][1].contains("distance_sigma_m"));  // no estimate
  EXPECT_EQ(m["objects"][1]["keypoints"], json({{1.0, 2.0}, {3.0, 4.0}, {5.0, 6.0}}));
  EXPECT_EQ(m["objects"][1]["polyline"][2], json({30.0, 12.0}));
  const auto schema = detections_schema();
  EXPECT_EQ(check(m, schema, schema, ""), "");
}

TEST(DetectionsMessage, AFrameWithNothingInViewHasAnEmptyListAndTheSchemaCatchesDrift) {
  const auto m = proto::detections_message("front", frame(), 640, 360, {});
  EXPECT_TRUE(m["objects"].is_array());
  EXPECT_TRUE(m["objects"].empty());
  const auto schema = detections_schema();
  EXPECT_EQ(check(m, schema, schema, ""), "");
  // The checker is not vacuous: a field the schema does not know, or one it requires missing.
  auto extra = m;
  extra["objects"] = json::array({{{"cls", "x"},
                                   {"id", 1},
                                   {"bbox", {0, 0, 1, 1}},
                                   {"distance_m", 0},
                                   {"score", 1},
                                   {"colour", "red"}}});
  EXPECT_NE(check(extra, schema, schema, "").find("colour"), std::string::npos);
  auto missing = m;
  missing.erase("rtp_ts");
  EXPECT_NE(check(missing, schema, schema, "").find("rtp_ts"), std::string::npos);
}
