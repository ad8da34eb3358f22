// The stitcher on a sweep rendered by the simulator's front camera: 36 frames, 10 deg apart,
// priors with a compass's 3 deg of heading error; the solved headings against the truth, the
// loop closed, the picture 2:1 and filled where the camera looked.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/SweepFrames.hpp"
#include "vehicle/photosphere/EquirectProjection.hpp"
#include "vehicle/photosphere/PhotosphereStitcher.hpp"

namespace scorpion::vehicle::photosphere {
namespace {

double heading_error_deg(double a, double b) {
  return std::abs(EquirectProjection::wrap((a - b) * M_PI / 180)) * 180 / M_PI;
}

const tests::SweepFrames& sweep() {
  static const tests::SweepFrames s(tests::SweepFrames::Options{});
  return s;
}

void dump(const cv::Mat& pano, const char* name) {
  if (const char* dir = std::getenv("SCORPION_PHOTOSPHERE_DUMP")) {
    cv::imwrite(std::string(dir) + "/" + name, pano);
  }
}

TEST(PhotosphereSweep, EveryHeadingRightAndTheLoopClosed) {
  PhotosphereStitcher::Options o;
  o.camera = sweep().camera();
  o.max_width = 2048;
  double last = -1;
  bool monotonic = true;
  const auto r = PhotosphereStitcher(o).stitch(sweep().frames(), [&](std::string_view, double f) {
    monotonic = monotonic && f >= last;
    last = f;
  });
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(monotonic);
  EXPECT_DOUBLE_EQ(last, 1.0);
  dump(r.pano, "sweep-priors.jpg");
  ASSERT_EQ(r.frames.size(), 36U);
  // The sweep as a whole is as far off north as the compass's mean error (3 deg / sqrt(36)
  // one sigma); within it, every frame is where it was, though the priors were off by up to
  // several degrees each.
  double sx = 0, sy = 0, worst_prior = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    EXPECT_TRUE(r.frames[i].placed) << "frame " << i;
    const double e = (r.frames[i].heading_deg - sweep().heading_deg(i)) * M_PI / 180;
    sx += std::cos(e);
    sy += std::sin(e);
    worst_prior = std::max(worst_prior, r.frames[i].prior_error_deg);
  }
  const double offset = std::atan2(sy, sx) * 180 / M_PI;
  double worst = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    worst = std::max(worst,
                     heading_error_deg(r.frames[i].heading_deg - offset, sweep().heading_deg(i)));
  }
  EXPECT_GT(worst_prior, 3.0);
  EXPECT_LT(std::abs(offset), 1.5);
  EXPECT_LT(worst, 0.15);
  EXPECT_TRUE(r.loop_closed);
  // The camera sits 0.25 m ahead of the axis the vehicle turns about, so near seabed shifts
  // against far seabed between frames (parallax a rotation cannot explain): about a pixel.
  EXPECT_LT(r.loop_rms_px, 2.0);
  EXPECT_LT(r.rms_px, 2.0);
  std::printf("rms %.2f px, loop %.2f px, offset %.3f deg, worst heading %.3f deg, pairs %d\n",
              r.rms_px, r.loop_rms_px, offset, worst, r.pairs);
  EXPECT_GE(r.coverage_deg, 359);
  EXPECT_EQ(r.pano.cols, 2048);
  EXPECT_EQ(r.pano.rows, 1024);
  // Every heading has the seabed on it below the horizon (no gap where the loop closes).
  const EquirectProjection p(r.pano.cols);
  const int row = static_cast<int>(p.row_of(-30 * M_PI / 180));
  cv::Mat grey;
  cv::cvtColor(r.pano.row(row), grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(grey), r.pano.cols);
}

TEST(PhotosphereSweep, PhotosWithoutAttitudeOrCamera) {
  // What `scorpion stitch` gets from a folder: the frames alone; the focal length from the
  // pairs, the horizon from the sweep, the first frame at heading 0.
  std::vector<SphereFrame> frames;
  for (const auto& f : sweep().frames()) frames.push_back({f.bgr, std::nullopt});
  PhotosphereStitcher::Options o;
  o.max_width = 2048;
  const auto r = PhotosphereStitcher(o).stitch(frames);
  ASSERT_TRUE(r.ok) << r.error;
  dump(r.pano, "sweep-bare.jpg");
  // The focal length that fits is a few percent longer than the lens's: the camera slides
  // sideways as it turns (see PhotosphereStitcher), and an unknown camera is a pinhole.
  EXPECT_NEAR(r.focal_px, sweep().camera().fx, 0.06 * sweep().camera().fx);
  double worst = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    EXPECT_TRUE(r.frames[i].placed) << "frame " << i;
    const double truth = sweep().heading_deg(i) - sweep().heading_deg(0);
    worst = std::max(worst, heading_error_deg(r.frames[i].heading_deg, truth));
    EXPECT_NEAR(r.frames[i].elevation_deg, -30, 2.0) << "frame " << i;
  }
  EXPECT_LT(worst, 1.5);
  EXPECT_TRUE(r.loop_closed);
  std::printf("focal %.1f px (truth %.1f), worst heading %.3f deg, rms %.2f px\n", r.focal_px,
              sweep().camera().fx, worst, r.rms_px);
}

TEST(PhotosphereSweep, RefusesFramesThatCannotBeStitched) {
  PhotosphereStitcher s;
  EXPECT_FALSE(s.stitch({}).ok);
  const cv::Mat grey(100, 100, CV_8UC3, cv::Scalar(40, 40, 40));
  const auto flat = s.stitch({{grey, std::nullopt}, {grey.clone(), std::nullopt}});
  EXPECT_FALSE(flat.ok);
  EXPECT_NE(flat.error.find("overlap"), std::string::npos) << flat.error;
  const auto mixed = s.stitch({{grey, std::nullopt}, {cv::Mat(50, 50, CV_8UC3), std::nullopt}});
  EXPECT_FALSE(mixed.ok);
  EXPECT_NE(mixed.error.find("frame 1"), std::string::npos) << mixed.error;
}

}  // namespace
}  // namespace scorpion::vehicle::photosphere
