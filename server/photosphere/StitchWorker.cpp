#include "server/photosphere/StitchWorker.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vehicle/photosphere/PhotosphereStitcher.hpp"

namespace scorpion::server::photosphere {

namespace fs = std::filesystem;
using nlohmann::json;

StitchWorker::StitchWorker(const PhotosphereStore& store, Progress progress, Done done)
    : store_(store), progress_(std::move(progress)), done_(std::move(done)) {
  thread_ = std::thread([this] { run(); });
}

StitchWorker::~StitchWorker() {
  stop();
}

void StitchWorker::submit(StitchJob job) {
  {
    const std::lock_guard lock(mu_);
    if (stopping_) return;
    jobs_.push_back(std::move(job));
  }
  cv_.notify_one();
}

void StitchWorker::stop() {
  {
    const std::lock_guard lock(mu_);
    stopping_ = true;
    jobs_.clear();
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

std::size_t StitchWorker::waiting() const {
  const std::lock_guard lock(mu_);
  return jobs_.size();
}

void StitchWorker::run() {
  for (;;) {
    StitchJob job;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (stopping_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    stitch(job);
  }
}

void StitchWorker::stitch(StitchJob& job) {
  namespace ps = vehicle::photosphere;
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path folder = store_.folder(job.id);
  std::vector<ps::SphereFrame> frames;
  frames.reserve(job.frames.size());
  progress_(job.id, "frames", 0.0);
  for (std::size_t i = 0; i < job.frames.size(); ++i) {
    cv::Mat bgr;
    cv::cvtColor(job.frames[i].i420, bgr, cv::COLOR_YUV2BGR_I420);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%02zu.jpg", i);
    cv::imwrite((folder / name).string(), bgr, {cv::IMWRITE_JPEG_QUALITY, 92});
    frames.push_back({bgr, job.frames[i].r_world_cam});
    job.frames[i].i420.release();
  }
  ps::PhotosphereStitcher::Options opt;
  opt.camera = job.camera;
  opt.max_width = job.max_width;
  const ps::PhotosphereStitcher stitcher(opt);
  const auto result = stitcher.stitch(
      frames, [this, &job](std::string_view stage, double f) { progress_(job.id, stage, f); });
  json meta = job.meta;
  meta["frames"] = frames.size();
  int placed = 0;
  for (const auto& f : result.frames) placed += f.placed ? 1 : 0;
  meta["placed"] = placed;
  meta["pairs"] = result.pairs;
  meta["loop_closed"] = result.loop_closed;
  meta["rms_px"] = result.rms_px;
  meta["coverage_deg"] = result.coverage_deg;
  meta["focal_px"] = result.focal_px;
  std::string error;
  bool ok = result.ok;
  if (ok) {
    meta["width"] = result.pano.cols;
    meta["height"] = result.pano.rows;
    // Written under a temporary name and renamed: the list shows a picture only when whole.
    const fs::path tmp = folder / "pano.tmp.jpg";
    if (!cv::imwrite(tmp.string(), result.pano, {cv::IMWRITE_JPEG_QUALITY, 90})) {
      ok = false;
      error = "cannot write " + tmp.string() + " (is photosphere.dir writable and not full?)";
    } else {
      std::error_code ec;
      fs::rename(tmp, folder / "pano.jpg", ec);
      if (ec) {
        ok = false;
        error = "cannot write " + (folder / "pano.jpg").string() + ": " + ec.message();
      }
    }
  } else {
    error = result.error;
  }
  meta["stitch_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  meta["ok"] = ok;
  if (!ok) meta["error"] = error;
  std::string meta_error;
  if (!store_.write_meta(job.id, meta, meta_error) && ok) {
    ok = false;
    error = meta_error;
  }
  done_(job.id, ok, error, meta);
}

}  // namespace scorpion::server::photosphere
