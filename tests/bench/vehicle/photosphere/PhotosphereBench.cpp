// The photosphere from a 36-frame 720p sweep rendered by the simulator's front camera, on one
// core: Scorpion's stitcher as the vehicle runs it (attitude priors, the camera's lens), as
// `scorpion stitch` runs it (photos alone), and OpenCV's cv::Stitcher (PANORAMA, its defaults)
// on the same frames. Prints time, success, the loop and the heading error against the truth;
// writes the pictures to build/<preset>/artifacts/photosphere-*.jpg.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/stitching.hpp>

#include "tests/support/SweepFrames.hpp"
#include "vehicle/photosphere/EquirectProjection.hpp"
#include "vehicle/photosphere/PhotosphereStitcher.hpp"

namespace ps = scorpion::vehicle::photosphere;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void ours(const char* name, const scorpion::tests::SweepFrames& sweep,
          const std::vector<ps::SphereFrame>& frames, const ps::PhotosphereStitcher::Options& o,
          bool relative) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = ps::PhotosphereStitcher(o).stitch(frames);
  const double s = seconds_since(t0);
  double worst = 0;
  int placed = 0;
  for (std::size_t i = 0; r.ok && i < r.frames.size(); ++i) {
    if (!r.frames[i].placed) continue;
    ++placed;
    const double truth = sweep.heading_deg(i) - (relative ? sweep.heading_deg(0) : 0);
    worst = std::max(worst, std::abs(ps::EquirectProjection::wrap(
                                (r.frames[i].heading_deg - truth) * std::numbers::pi / 180)) *
                                180 / std::numbers::pi);
  }
  std::printf(
      "%-28s %6.2f s  %s  placed %d/%zu  pairs %d  loop %s (%.2f px)  rms %.2f px  focal %.1f px  "
      "worst heading %.2f deg  %dx%d\n",
      name, s, r.ok ? "ok  " : "FAIL", placed, frames.size(), r.pairs,
      r.loop_closed ? "closed" : "open", r.loop_rms_px, r.rms_px, r.focal_px, worst, r.pano.cols,
      r.pano.rows);
  if (r.ok) {
    cv::imwrite(std::string(SCORPION_ARTIFACTS_DIR) + "/photosphere-" + name + ".jpg", r.pano,
                {cv::IMWRITE_JPEG_QUALITY, 90});
  }
}

// cv::Stitcher in PANORAMA mode with its defaults (ORB at 0.6 Mpx, BestOf2Nearest, ray bundle
// adjustment, spherical warp, graph-cut seams, multi-band), or with another feature detector.
void opencv(const char* name, const std::vector<cv::Mat>& images, cv::Ptr<cv::Feature2D> features) {
  auto stitcher = cv::Stitcher::create(cv::Stitcher::PANORAMA);
  if (features) stitcher->setFeaturesFinder(features);
  cv::Mat pano;
  cv::Stitcher::Status status = cv::Stitcher::ERR_NEED_MORE_IMGS;
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  try {
    status = stitcher->stitch(images, pano);
  } catch (const cv::Exception& e) {
    why = e.what();
  }
  const double s = seconds_since(t0);
  std::printf("%-28s %6.2f s  %s  placed %zu/%zu  %dx%d (status %d)%s%s\n", name, s,
              status == cv::Stitcher::OK ? "ok  " : "FAIL",
              status == cv::Stitcher::OK ? stitcher->component().size() : 0, images.size(),
              pano.cols, pano.rows, static_cast<int>(status),
              why.empty() ? "" : " threw: ", why.c_str());
  if (status == cv::Stitcher::OK) {
    cv::imwrite(std::string(SCORPION_ARTIFACTS_DIR) + "/photosphere-" + name + ".jpg", pano,
                {cv::IMWRITE_JPEG_QUALITY, 90});
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const int count = argc > 1 ? std::atoi(argv[1]) : 36;
  cv::setNumThreads(1);  // one core, for every OpenCV stage of both stitchers
  std::filesystem::create_directories(SCORPION_ARTIFACTS_DIR);
  scorpion::tests::SweepFrames::Options so;
  so.frames = count;
  so.width = 1280;
  so.height = 720;
  const auto t_render = std::chrono::steady_clock::now();
  const scorpion::tests::SweepFrames sweep(so);
  std::printf("%d frames of %dx%d rendered in %.1f s (not counted)\n", count, so.width, so.height,
              seconds_since(t_render));

  ps::PhotosphereStitcher::Options vehicle;
  vehicle.camera = sweep.camera();
  ours("scorpion-vehicle", sweep, sweep.frames(), vehicle, false);
  std::vector<ps::SphereFrame> bare;
  std::vector<cv::Mat> images;
  for (const auto& f : sweep.frames()) {
    bare.push_back({f.bgr, std::nullopt});
    images.push_back(f.bgr);
  }
  ours("scorpion-photos-only", sweep, bare, {}, true);

  opencv("opencv-stitcher", images, nullptr);
  opencv("opencv-stitcher-sift", images, cv::SIFT::create());
  // The same on the first third of the sweep (an arc, no loop), to tell failing on the loop from
  // failing on the frames.
  const std::vector<cv::Mat> arc(images.begin(),
                                 images.begin() + static_cast<long>(images.size() / 3));
  opencv("opencv-stitcher-arc", arc, nullptr);
  return 0;
}
