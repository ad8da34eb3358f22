// Camera settings: defaults, every problem named, the pipeline text of each kind, and the
// `cameras` configuration section.
#include <gtest/gtest.h>

#include "server/ServerConfig.hpp"
#include "server/video/CameraJson.hpp"
#include "vehicle/media/capture/PipelineDescription.hpp"

using namespace scorpion::vehicle::media::capture;

TEST(CameraConfig, DefaultsAreTheSimulatorsFrontAndWideCameras) {
  const auto d = default_cameras();
  ASSERT_EQ(d.size(), 2U);
  EXPECT_EQ(d[0].id, "front");
  EXPECT_EQ(d[1].id, "wide");
  for (const auto& c : d) {
    EXPECT_EQ(c.kind, CameraKind::kSynthetic);
    EXPECT_EQ(c.width, 640);
    EXPECT_EQ(c.height, 360);
    EXPECT_TRUE(c.problems().empty());
  }
  EXPECT_NEAR(d[1].intrinsics().hfov_deg(), 102, 1e-6);
}

TEST(CameraConfig, ProblemsNameTheCameraAndTheField) {
  CameraConfig c;
  c.id = "front";
  c.width = 641;
  c.fps = 0;
  c.kind = CameraKind::kV4l2;
  const auto p = c.problems();
  ASSERT_EQ(p.size(), 3U);
  EXPECT_NE(p[0].find("camera 'front': width must be an even"), std::string::npos) << p[0];
  EXPECT_NE(p[1].find("fps"), std::string::npos);
  EXPECT_NE(p[2].find("needs 'device'"), std::string::npos);
  c = CameraConfig{};
  c.id = "x";
  c.kind = CameraKind::kRtp;
  c.uri = "70000";
  EXPECT_EQ(c.problems().size(), 1U);
  c.uri = "5004";
  EXPECT_TRUE(c.problems().empty());
}

TEST(PipelineDescription, EachKindPassesItsCodecThroughWhereItCan) {
  CameraConfig c;
  c.id = "cam";
  c.kind = CameraKind::kV4l2;
  c.device = "/dev/video0";
  auto d = PipelineDescription::for_camera(c);
  EXPECT_TRUE(d.jpeg_source);
  ASSERT_NE(d.find("src_caps"), nullptr);
  EXPECT_EQ(d.find("src_caps")->props.at(0).second,
            "image/jpeg,width=640,height=360,framerate=15/1");
  ASSERT_NE(d.find("jpeg_tee"), nullptr)
      << "a USB camera's JPEG goes to the MJPEG viewers as it is";
  EXPECT_EQ(d.find("jpeg_tee")->factory, "tee");
  EXPECT_NE(d.text().find("v4l2src name=src device=/dev/video0 ! capsfilter"), std::string::npos)
      << d.text();
  c.v4l2_format = "raw";
  d = PipelineDescription::for_camera(c);
  EXPECT_FALSE(d.jpeg_source);
  EXPECT_EQ(d.find("jpeg_tee"), nullptr);
  c.kind = CameraKind::kRtsp;
  c.uri = "rtsp://cam/stream";
  d = PipelineDescription::for_camera(c);
  EXPECT_TRUE(d.h264_source);
  ASSERT_NE(d.find("h264_tee"), nullptr);
  EXPECT_EQ(d.text().find("x264enc"), std::string::npos) << "H.264 is never re-encoded";
  // rtspsrc's pads appear once the stream is described: linked then, by their caps.
  ASSERT_NE(d.find("depay"), nullptr);
  EXPECT_EQ(d.find("depay")->after, "src");
  EXPECT_EQ(d.find("depay")->dynamic_caps, "application/x-rtp");
  // Every branch is fed I420 (not BGR or 4:4:4) at the configured size from the raw tee.
  ASSERT_GE(d.elements.size(), 2U);
  EXPECT_EQ(d.elements.back().name, "raw_tee");
  EXPECT_EQ(d.elements[d.elements.size() - 2].props.at(0).second,
            "video/x-raw,format=I420,width=640,height=360");
  // A recording: decodebin's video and audio pads go to their own elements.
  c.kind = CameraKind::kFile;
  c.uri = "/tmp/a file.mkv";
  d = PipelineDescription::for_camera(c);
  ASSERT_NE(d.find("file_video"), nullptr);
  EXPECT_EQ(d.find("file_video")->dynamic_caps, "video/");
  EXPECT_EQ(d.find("file_audio")->dynamic_caps, "audio/");
  EXPECT_EQ(d.find("src")->props.at(0).second, "/tmp/a file.mkv") << "no quoting needed";
  EXPECT_NE(d.find("rate"), nullptr) << "a recording is held to the configured rate";
}

TEST(CameraJson, CamerasSectionReplacesTheDefaultsAndNamesBadFields) {
  scorpion::server::ServerConfig cfg;
  scorpion::server::apply_config_json(
      nlohmann::json::parse(R"({"cameras": {"front": {"kind": "test", "fps": 30},
                                            "usb": {"kind": "v4l2", "device": "/dev/video2"}}})"),
      cfg, "test");
  ASSERT_EQ(cfg.cameras.size(), 2U);
  EXPECT_EQ(cfg.cameras[0].id, "front");
  EXPECT_EQ(cfg.cameras[0].kind, CameraKind::kTest);
  EXPECT_EQ(cfg.cameras[0].fps, 30);
  EXPECT_NEAR(cfg.cameras[0].hfov_deg, 66, 1e-9);  // a known id keeps its fields of view
  EXPECT_EQ(cfg.cameras[1].device, "/dev/video2");
  const auto j = scorpion::server::config_json(cfg);
  EXPECT_EQ(j["cameras"]["usb"]["kind"], "v4l2");

  scorpion::server::apply_config_json(nlohmann::json::parse(R"({"cameras": {}})"), cfg, "test");
  EXPECT_TRUE(cfg.cameras.empty());

  auto error_of = [](const char* text) {
    scorpion::server::ServerConfig c;
    try {
      scorpion::server::apply_config_json(nlohmann::json::parse(text), c, "file");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(R"({"cameras": {"front": {"kind": "webcam"}}})").find("allowed: synthetic"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cameras": {"front": {"fps": "fast"}}})").find("key 'fps'"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cameras": {"front": {"colour": 1}}})").find("unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cameras": {"front": {"width": 641}}})").find("width must be an even"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cameras": {"front": {"kind": "rtsp"}}})").find("rtsp://"),
            std::string::npos);
}
