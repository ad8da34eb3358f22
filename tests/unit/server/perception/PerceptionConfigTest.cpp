#include <gtest/gtest.h>

#include "server/ServerConfig.hpp"
#include "server/perception/PerceptionConfig.hpp"
#include "vehicle/perception/dnn/ShippedModel.hpp"

using namespace scorpion::server;
using nlohmann::json;

TEST(PerceptionConfig, ASectionPerCameraWithPreprocessingAndAModel) {
  ServerConfig cfg;
  apply_config_json(json::parse(R"({"perception": {"front": {
      "preprocess": {"white_balance": true, "clahe_tiles": 4},
      "yolo": {"model": "m.onnx", "layout": "yolox", "input_width": 320, "input_height": 192,
               "rgb": true, "class_thresholds": {"jellyfish": 0.4}}}}})"),
                    cfg, "test");
  ASSERT_EQ(cfg.perception.count("front"), 1U);
  const auto& f = cfg.perception.at("front");
  EXPECT_TRUE(f.preprocess.white_balance);
  EXPECT_FALSE(f.preprocess.clahe);
  EXPECT_EQ(f.preprocess.clahe_tiles, 4);
  ASSERT_TRUE(f.yolo);
  EXPECT_EQ(f.yolo->layout, scorpion::vehicle::perception::dnn::OutputLayout::kYolox);
  EXPECT_EQ(f.yolo->input_width, 320);
  EXPECT_EQ(f.yolo->rgb, true);
  EXPECT_FALSE(f.yolo->centred);  // unset: the layout's default
  EXPECT_FLOAT_EQ(f.yolo->class_thresholds.at("jellyfish"), 0.4F);
  const json back = config_json(cfg)["perception"]["front"];
  EXPECT_EQ(back["yolo"]["layout"], "yolox");
  EXPECT_EQ(back["preprocess"]["clahe_tiles"], 4);
}

TEST(PerceptionConfig, BadValuesNameTheKey) {
  ServerConfig cfg;
  auto fails_with = [&](const char* text, const std::string& what) {
    try {
      apply_config_json(json::parse(text), cfg, "cfg");
      ADD_FAILURE() << "accepted " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails_with(R"({"perception": {"front": {"preprocess": {"clahe_tiles": 0}}}})",
             "perception.front.preprocess.clahe_tiles");
  fails_with(R"({"perception": {"front": {"preprocess": {"sharpen": true}}}})",
             "unknown key 'sharpen'");
  fails_with(R"({"perception": {"front": {"yolo": {"layout": "yolov9", "model": "m"}}}})",
             "layout 'yolov9': allowed auto, ultralytics, yolov5, yolox");
  fails_with(R"({"perception": {"front": {"yolo": {"classes": "c.names"}}}})",
             "perception.front.yolo.model");
  fails_with(R"({"perception": {"front": {"yolo": {"model": "m", "input_width": 100}}}})",
             "input_width 100: must be a multiple of 32");
  fails_with(R"({"perception": {"front": {"detectors": ["sonar"]}}})",
             "perception.front.detectors[0]': unknown detector 'sonar'");
  fails_with(R"({"perception": {"front": {"detectors": "markers"}}})", "must be an array");
}

TEST(PerceptionConfig, PartialUpdatesKeepWhatIsNotGiven) {
  scorpion::vehicle::perception::preprocess::PreprocessConfig c;
  c.clahe = true;
  EXPECT_FALSE(perception::read_preprocess(json{{"white_balance", true}}, c));
  EXPECT_TRUE(c.clahe);
  EXPECT_TRUE(c.white_balance);
  const auto e = perception::read_preprocess(json{{"clahe", "yes"}}, c);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field, "clahe");
  EXPECT_TRUE(c.clahe);  // unchanged on an error
}

TEST(PerceptionConfig, PixelDetectorsDefaultToMarkersAndCracksButNotOnTestPatterns) {
  using scorpion::vehicle::media::capture::CameraConfig;
  using scorpion::vehicle::media::capture::CameraKind;
  CameraConfig front;
  front.id = "front";
  front.kind = CameraKind::kSynthetic;
  CameraConfig test = front;
  test.id = "bars";
  test.kind = CameraKind::kTest;
  perception::PerceptionConfig cfg;
  EXPECT_EQ(perception::pixel_detectors_for(front, cfg),
            (std::vector<std::string>{"markers", "cracks"}));
  EXPECT_TRUE(perception::pixel_detectors_for(test, cfg).empty());
  cfg["front"].detectors = std::vector<std::string>{"cracks"};
  cfg["bars"].detectors = std::vector<std::string>{"markers"};
  EXPECT_EQ(perception::pixel_detectors_for(front, cfg), (std::vector<std::string>{"cracks"}));
  EXPECT_EQ(perception::pixel_detectors_for(test, cfg), (std::vector<std::string>{"markers"}));
  cfg["front"].detectors = std::vector<std::string>{};
  EXPECT_TRUE(perception::pixel_detectors_for(front, cfg).empty());
}

TEST(PerceptionConfig, TheFrontCameraRunsTheShippedModelUnlessToldOtherwise) {
  using scorpion::vehicle::media::capture::CameraConfig;
  using scorpion::vehicle::media::capture::CameraKind;
  CameraConfig front;
  front.id = "front";
  CameraConfig down = front;
  down.id = "down";
  CameraConfig bars = front;
  bars.kind = CameraKind::kTest;
  perception::PerceptionConfig cfg;
  const auto d = perception::yolo_for(front, cfg, "/models");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->model, "/models/scorpion-objects.onnx");
  EXPECT_EQ(d->classes, "/models/scorpion-objects.names");
  EXPECT_EQ(d->layout, scorpion::vehicle::perception::dnn::OutputLayout::kUltralytics);
  EXPECT_FALSE(perception::yolo_for(down, cfg, "/models"));
  EXPECT_FALSE(perception::yolo_for(bars, cfg, "/models"));  // a test pattern on "front"

  ServerConfig sc;
  apply_config_json(json::parse(R"({"perception": {"front": {"yolo": null},
      "down": {"yolo": {"model": "d.onnx"}}}})"),
                    sc, "test");
  EXPECT_FALSE(perception::yolo_for(front, sc.perception, "/models"));
  ASSERT_TRUE(perception::yolo_for(down, sc.perception, "/models"));
  EXPECT_EQ(perception::yolo_for(down, sc.perception, "/models")->model, "d.onnx");
  EXPECT_TRUE(perception::perception_json(sc.perception)["front"]["yolo"].is_null());
}

TEST(PerceptionConfig, KnownSizesAreReadByClassAndDefaultToTheSimulatorsMarkers) {
  ServerConfig cfg;
  EXPECT_EQ(perception::known_sizes_or_default(cfg.known_sizes_m).at("marker_red_T"), 0.5);
  apply_config_json(json::parse(R"({"perception": {"known_sizes_m": {"marker_blue_square": 0.25},
                                     "front": {"detectors": ["markers"]}}})"),
                    cfg, "test");
  ASSERT_TRUE(cfg.known_sizes_m);
  EXPECT_EQ(perception::known_sizes_or_default(cfg.known_sizes_m),
            (scorpion::vehicle::measure::KnownSizes{{"marker_blue_square", 0.25}}));
  EXPECT_EQ(cfg.perception.count("known_sizes_m"), 0U);  // not a camera
  EXPECT_EQ(config_json(cfg)["perception"]["known_sizes_m"]["marker_blue_square"], 0.25);
  for (const auto& [text, key] : std::vector<std::pair<const char*, std::string>>{
           {R"({"marker_red_T": -0.5})", "perception.known_sizes_m.marker_red_T"},
           {R"({"marker_red_T": "big"})", "perception.known_sizes_m.marker_red_T"},
           {R"([0.3])", "perception.known_sizes_m'"}}) {
    try {
      perception::known_sizes_from_json(json::parse(text), "test");
      ADD_FAILURE() << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(PerceptionConfig, AKnownSizeForAClassNoDetectorNamesIsAnError) {
  const auto cameras = scorpion::vehicle::media::capture::default_cameras();
  const perception::PerceptionConfig none;
  const std::string models = scorpion::vehicle::perception::dnn::ShippedModel::default_dir();
  EXPECT_NO_THROW(perception::check_known_sizes(
      {{"marker_red_T", 0.5}, {"jellyfish", 0.25}, {"crack", 1.0}}, cameras, none, models));
  try {
    perception::check_known_sizes({{"marker_purple_T", 0.3}}, cameras, none, models);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("perception.known_sizes_m.marker_purple_T"),
              std::string::npos)
        << e.what();
  }
}
