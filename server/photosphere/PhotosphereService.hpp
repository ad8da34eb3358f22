#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/FieldReader.hpp"
#include "server/Net.hpp"
#include "server/RestApi.hpp"
#include "server/ServerConfig.hpp"
#include "server/photosphere/AttitudeHistory.hpp"
#include "server/photosphere/PhotosphereStore.hpp"
#include "server/photosphere/StitchWorker.hpp"
#include "server/photosphere/SweepTracker.hpp"
#include "vehicle/media/CameraSet.hpp"

namespace scorpion::server {
class VehicleGateway;
class WsHub;
}  // namespace scorpion::server

namespace scorpion::server::photosphere {

// The photosphere from the console: the pilot starts the control loop's yaw sweep on a camera
// (REST POST /api/v1/photosphere or `start_photosphere` on /ws; the loop switches to station
// keeping itself and refuses when disarmed or without a position estimate), each frame the
// sweep says is due is grabbed from that camera's newest raw frame with the vehicle's attitude
// of that moment, the finished sweep is stitched by the StitchWorker and kept in the data folder
// (PhotosphereStore); DELETE or `abort_photosphere` (and the pilot's sticks, in the loop) end
// it. Every console gets `photosphere` progress messages: the heading turned and frames taken,
// then the stitcher's stage and fraction, then the picture's URL or the error. Network thread
// only, except the worker's callbacks, which are posted here.
class PhotosphereService {
 public:
  using Done = std::function<void(const std::optional<proto::FieldError>& err)>;

  PhotosphereService(net::io_context& ioc, VehicleGateway& gateway, WsHub& hub,
                     vehicle::media::CameraSet& cameras, const ServerConfig& cfg);
  ~PhotosphereService();
  PhotosphereService(const PhotosphereService&) = delete;
  PhotosphereService& operator=(const PhotosphereService&) = delete;

  // True when the path is one of this service's (the answer has been or will be sent):
  // GET/POST/DELETE /api/v1/photosphere, GET /api/v1/photospheres, GET .../{id}.jpg.
  bool handle(const Request& req, const std::string& path, const RestApi::Respond& respond);
  // body: {"camera": "front", "rate_deg_s": 5, "step_deg": 10}, every field optional. done
  // gets nothing once the loop's sweep runs, or the error naming the field (or the state).
  void start(const nlohmann::json& body, Done done);
  void abort(Done done);
  // The current sweep or stitch as the `photosphere` message carries it.
  [[nodiscard]] nlohmann::json status_json() const;
  // Ends a running sweep (the loop's abort), stops the worker; idempotent.
  void stop();

  // The HTTP status for an error of start() or abort().
  static http::status status_for(const proto::FieldError& e);

 private:
  enum class Phase : std::uint8_t {
    kIdle,
    kStarting,
    kSweeping,
    kStitching,
    kDone,
    kFailed,
    kAborted
  };
  struct Current {
    Phase phase = Phase::kIdle;
    std::string id;  // once stitching
    std::string camera;
    double rate_deg_s = 0;
    double step_deg = 0;
    std::int64_t started_utc_us = 0;
    int frames = 0;
    int frame_count = 0;
    double turned_deg = 0;
    double sweep_progress = 0;
    std::string stage;
    double stitch_progress = 0;
    std::string reason;  // why the sweep was aborted
    std::string error;   // why the stitch failed
    nlohmann::json result;
  };
  void poll();
  // The frame that came due: the first one captured after it, with the attitude of its
  // capture time; false while that frame has not arrived yet.
  bool grab_pending();
  void finish_sweep();
  void on_progress(const std::string& id, const std::string& stage, double fraction);
  void on_done(const std::string& id, bool ok, const std::string& error,
               const nlohmann::json& meta);
  void broadcast();
  void serve_pano(const Request& req, const std::string& id, const RestApi::Respond& respond);

  net::io_context& ioc_;
  VehicleGateway& gateway_;
  WsHub& hub_;
  vehicle::media::CameraSet& cameras_;
  PhotosphereStore store_;
  int max_width_;
  Current current_;
  std::optional<SweepTracker> tracker_;
  std::vector<CapturedFrame> frames_;
  AttitudeHistory history_;
  int owed_ = 0;                       // frames due and not grabbed yet
  std::int64_t pending_after_ns_ = 0;  // the oldest owed: captured at or after this (loop time)
  std::int64_t last_taken_ns_ = 0;     // the capture time of the last picture taken (each once)
  vehicle::image::CameraIntrinsics intrinsics_;
  net::steady_timer timer_;
  std::int64_t last_broadcast_ns_ = 0;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
  StitchWorker worker_;  // last: its thread goes first
};

}  // namespace scorpion::server::photosphere
