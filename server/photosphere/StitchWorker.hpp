#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>

#include "server/photosphere/PhotosphereStore.hpp"
#include "vehicle/image/CameraIntrinsics.hpp"

namespace scorpion::server::photosphere {

// One frame of a sweep as grabbed: the camera's raw picture (packed I420, a copy) and where
// the camera looked then (camera -> NED, from the vehicle's attitude and the camera's mount).
struct CapturedFrame {
  cv::Mat i420;
  Eigen::Matrix3d r_world_cam = Eigen::Matrix3d::Identity();
};

// A finished sweep to stitch into its folder of the store.
struct StitchJob {
  std::string id;
  std::vector<CapturedFrame> frames;
  vehicle::image::CameraIntrinsics camera;
  int max_width = 4096;
  nlohmann::json meta;  // what the sweep was (camera, rate, times); the stitcher's figures join
};

// Stitches the photospheres on a thread of its own, one at a time in the order they came, so
// that neither the network thread nor the control loop ever waits for it: the frames to BGR and
// to frame_NN.jpg, PhotosphereStitcher, pano.jpg (equirectangular, 2:1) and photosphere.json.
// Its callbacks run on its thread: post them where they belong.
class StitchWorker {
 public:
  using Progress = std::function<void(const std::string& id, std::string_view stage, double)>;
  // ok, or the error (what went wrong, what to do); meta is what photosphere.json holds.
  using Done = std::function<void(const std::string& id, bool ok, const std::string& error,
                                  const nlohmann::json& meta)>;

  StitchWorker(const PhotosphereStore& store, Progress progress, Done done);
  ~StitchWorker();  // stop()
  StitchWorker(const StitchWorker&) = delete;
  StitchWorker& operator=(const StitchWorker&) = delete;

  void submit(StitchJob job);
  // The job in progress finishes, the waiting ones are dropped; joins. Idempotent.
  void stop();
  [[nodiscard]] std::size_t waiting() const;

 private:
  void run();
  void stitch(StitchJob& job);

  const PhotosphereStore& store_;
  Progress progress_;
  Done done_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<StitchJob> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace scorpion::server::photosphere
