// `scorpion synth --kind chessboard` then `scorpion calibrate`: the offline calibration from
// rendered views, its YAML and its errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/unit/server/tools/CliRun.hpp"
#include "vehicle/calibration/CalibrationFile.hpp"

using namespace scorpion::server::tools::testing;
namespace fs = std::filesystem;

TEST(CalibrateCommand, SolvesRenderedViewsAndWritesOpenCvYaml) {
  const TempDir dir("scorpion_calibrate");
  const auto views = dir.path / "views";
  const auto made = cli({"synth", "--kind", "chessboard", "--count", "12", "--seed", "2", "--out",
                         views.string(), "--camera", "wide"});
  ASSERT_EQ(made.code, 0) << made.err;
  ASSERT_TRUE(fs::exists(views / "view-011.png"));
  const auto yml = dir.path / "wide.yml";
  const auto r = cli({"calibrate", "--dir", views.string(), "--board", "9x6", "--square", "0.025",
                      "--out", yml.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["views"].size(), 12u);
  EXPECT_LT(j["rms_px"].get<double>(), 0.3);
  std::string error;
  const auto truth =
      scorpion::vehicle::calibration::CalibrationFile::load((views / "truth.yml").string(), error);
  ASSERT_TRUE(truth.has_value()) << error;
  const auto solved = scorpion::vehicle::calibration::CalibrationFile::load(yml.string(), error);
  ASSERT_TRUE(solved.has_value()) << error;
  EXPECT_NEAR(solved->fx / truth->fx, 1, 0.005);
  EXPECT_NEAR(solved->cx, truth->cx, 2);
  EXPECT_NEAR(solved->distortion[0], truth->distortion[0], 0.02);
  // The text form names what it found.
  const auto text = cli({"calibrate", "--dir", views.string(), "--board", "9x6", "--square",
                         "0.025", "--out", yml.string()});
  EXPECT_NE(text.out.find("12 of 12 views"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("RMS reprojection error"), std::string::npos);
}

TEST(CalibrateCommand, RefusesBadOptionsAndTooFewViewsByName) {
  const TempDir dir("scorpion_calibrate_bad");
  auto r = cli({"calibrate", "--dir", dir.path.string(), "--board", "9by6", "--square", "0.025"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--board"), std::string::npos) << r.err;
  r = cli({"calibrate", "--dir", dir.path.string(), "--board", "9x6", "--square", "0.025"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no .png or .jpg"), std::string::npos) << r.err;
  r = cli({"calibrate", "--dir", (dir.path / "missing").string(), "--board", "9x6", "--square",
           "0.025"});
  EXPECT_EQ(r.code, 2);
  // Views without a board: the solve cannot run, and says how many it needs.
  ASSERT_EQ(cli({"synth", "--kind", "markers", "--count", "2", "--seed", "1", "--out",
                 (dir.path / "set").string()})
                .code,
            0);
  r = cli({"calibrate", "--dir", (dir.path / "set" / "images").string(), "--board", "9x6",
           "--square", "0.025"});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("at least 3"), std::string::npos) << r.err;
  r = cli({"synth", "--kind", "chessboard", "--count", "2", "--seed", "1", "--out",
           (dir.path / "x").string(), "--camera", "rear"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("front or wide"), std::string::npos) << r.err;
}
