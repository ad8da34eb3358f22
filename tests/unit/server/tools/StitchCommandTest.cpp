// `scorpion stitch` on a folder of photos: a sweep rendered by the simulator's front camera
// written as JPEGs (no attitude, no camera), stitched into a 2:1 picture with the loop closed;
// and its errors, by option.
#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/SweepFrames.hpp"
#include "tests/unit/server/tools/CliRun.hpp"

using namespace scorpion::server::tools::testing;
namespace fs = std::filesystem;

TEST(StitchCommand, AFolderOfSweepPhotosBecomesAClosedPhotosphere) {
  const TempDir dir("scorpion_stitch");
  scorpion::tests::SweepFrames::Options o;
  o.frames = 24;
  const scorpion::tests::SweepFrames sweep(o);
  const auto photos = dir.path / "photos";
  fs::create_directories(photos);
  for (std::size_t i = 0; i < sweep.frames().size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%03zu.jpg", i);
    ASSERT_TRUE(cv::imwrite((photos / name).string(), sweep.frames()[i].bgr));
  }
  const auto pano = dir.path / "pano.jpg";
  const auto r = cli(
      {"stitch", "--dir", photos.string(), "--out", pano.string(), "--width", "2048", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["placed"].get<int>(), 24);
  EXPECT_TRUE(j["loop_closed"].get<bool>());
  EXPECT_EQ(j["width"].get<int>(), 2048);
  EXPECT_EQ(j["height"].get<int>(), 1024);
  EXPECT_EQ(j["photos"][0]["name"], "frame-000.jpg");
  EXPECT_NEAR(j["photos"][0]["heading_deg"].get<double>(), 0, 1e-6);
  // 15 deg a photo, east positive: photo 6 looks east.
  EXPECT_NEAR(j["photos"][6]["heading_deg"].get<double>(), 90, 1.5);
  const cv::Mat written = cv::imread(pano.string());
  EXPECT_EQ(written.cols, 2048);
  EXPECT_EQ(written.rows, 1024);
  const auto text =
      cli({"stitch", "--dir", photos.string(), "--out", pano.string(), "--width", "1024"});
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("24 of 24 photos placed"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("loop closed"), std::string::npos) << text.out;
}

TEST(StitchCommand, RefusesBadOptionsByName) {
  const TempDir dir("scorpion_stitch_bad");
  auto r = cli({"stitch", "--dir", (dir.path / "missing").string(), "--out", "p.jpg"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--dir"), std::string::npos) << r.err;
  r = cli({"stitch", "--dir", dir.path.string(), "--out", "p.jpg"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("at least 2"), std::string::npos) << r.err;
  r = cli({"stitch", "--dir", dir.path.string(), "--out", "p.jpg", "--width", "1001"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--width"), std::string::npos) << r.err;
  r = cli({"stitch", "--dir", dir.path.string(), "--out", "p.jpg", "--calib",
           (dir.path / "none.yml").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--calib"), std::string::npos) << r.err;
  // Two flat photos: nothing to match, exit 3 and why.
  const cv::Mat flat(120, 160, CV_8UC3, cv::Scalar(60, 80, 70));
  ASSERT_TRUE(cv::imwrite((dir.path / "a.png").string(), flat));
  ASSERT_TRUE(cv::imwrite((dir.path / "b.png").string(), flat));
  r = cli({"stitch", "--dir", dir.path.string(), "--out", (dir.path / "p.jpg").string()});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("overlap"), std::string::npos) << r.err;
  // Photos of two sizes.
  ASSERT_TRUE(cv::imwrite((dir.path / "c.png").string(), cv::Mat(60, 80, CV_8UC3, cv::Scalar(1))));
  r = cli({"stitch", "--dir", dir.path.string(), "--out", (dir.path / "p.jpg").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("same camera"), std::string::npos) << r.err;
}
