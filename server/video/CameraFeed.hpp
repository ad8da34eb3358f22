#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "server/video/CameraCalibration.hpp"
#include "vehicle/media/MjpegBranch.hpp"
#include "vehicle/media/capture/CameraPipeline.hpp"

namespace scorpion::server::video {

// One camera as the network side sees it: its pipeline in the camera set (or why it could not
// be built), its two MJPEG branches there, the newest JPEG of each stream (plain and burned-in
// overlay) shared by every viewer, who is waiting for the next one, and the per-client statistics.
// Encoder demand follows the number of viewers (and snapshots waiting), so nothing is encoded while
// nobody watches.
class CameraFeed {
 public:
  using EncodedFrame = vehicle::media::capture::EncodedFrame;
  // Counters of one MJPEG client (written by its session, read by GET .../stats).
  struct Client {
    std::uint64_t id = 0;
    std::string peer;
    bool overlay = false;
    std::atomic<std::uint64_t> sent{0};
    std::atomic<std::uint64_t> skipped{0};
    std::atomic<std::uint64_t> bytes{0};
    std::atomic<bool> open{true};
  };

  // pipeline: the camera set's (it outlives the feed), or nullptr with the build error.
  CameraFeed(vehicle::media::capture::CameraConfig cfg,
             vehicle::media::capture::CameraPipeline* pipeline, std::string build_error);

  [[nodiscard]] const std::string& id() const { return cfg_.id; }
  [[nodiscard]] const vehicle::media::capture::CameraConfig& config() const { return cfg_; }
  // nullptr when the camera could not be built (build_error() says why).
  [[nodiscard]] vehicle::media::capture::CameraPipeline* pipeline() const { return pipeline_; }
  [[nodiscard]] const std::string& build_error() const { return build_error_; }
  // The camera's MJPEG branches (plain, overlay), attached in the camera set; before start.
  void set_mjpeg(vehicle::media::MjpegBranch* plain, vehicle::media::MjpegBranch* overlay) {
    mjpeg_[0] = plain;
    mjpeg_[1] = overlay;
  }

  // From the pipeline's encoder thread: the newest JPEG; wakes whoever waits for it.
  void publish(const EncodedFrame& f);
  // The newest JPEG of a stream and its number (1, 2, ... per stream); false when none yet.
  bool latest(bool overlay, EncodedFrame& out, std::uint64_t& n) const;
  // Calls wake (from the thread that publishes: post to your own executor) once a JPEG
  // numbered above after_n exists; at once if it already does.
  void when_newer(bool overlay, std::uint64_t after_n, std::function<void()> wake);

  // A viewer (MJPEG client or a waiting snapshot) starts or stops wanting a stream.
  void add_demand(bool overlay, int delta);
  std::shared_ptr<Client> add_client(std::string peer, bool overlay);
  void client_closed(const std::shared_ptr<Client>& c);

  // The camera for GET /api/v1/cameras, its model from `calibration` (the file once calibrated).
  [[nodiscard]] nlohmann::json info_json(const CameraCalibration& calibration) const;
  [[nodiscard]] nlohmann::json stats_json() const;
  [[nodiscard]] std::string status() const;  // playing, stalled, failed, starting

 private:
  struct Stream {
    EncodedFrame frame;
    std::uint64_t n = 0;
    int demand = 0;
    std::vector<std::function<void()>> waiters;
  };

  vehicle::media::capture::CameraConfig cfg_;
  vehicle::media::capture::CameraPipeline* pipeline_;
  vehicle::media::MjpegBranch* mjpeg_[2] = {nullptr, nullptr};  // [0] plain, [1] overlay
  std::string build_error_;
  mutable std::mutex mu_;
  Stream streams_[2];  // [0] plain, [1] overlay
  std::uint64_t next_client_ = 1;
  std::vector<std::shared_ptr<Client>> clients_;  // open ones and the last closed ones
};

}  // namespace scorpion::server::video
