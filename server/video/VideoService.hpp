#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/thread_pool.hpp>

#include "server/Net.hpp"
#include "server/video/CameraCalibration.hpp"
#include "server/video/CameraFeed.hpp"
#include "vehicle/core/Clock.hpp"
#include "vehicle/media/CameraSet.hpp"
#include "vehicle/media/capture/FreezeDetector.hpp"
#include "vehicle/sim/camera/SyntheticFeed.hpp"
#include "vehicle/sim/camera/SyntheticViewFactory.hpp"

namespace scorpion::server {
class WsHub;
class VehicleGateway;
}  // namespace scorpion::server

namespace scorpion::server::video {

// The cameras on the network side: has the camera set build one pipeline per configured camera
// (a camera that cannot be built is listed as failed with the reason; the server goes on),
// serves MJPEG,
// snapshots and the cameras REST API, turns camera events into alerts and detections into
// `detections` messages on /ws. Pipeline threads only post to the io_context.
class MjpegSession;

class VideoService {
 public:
  using Respond = std::function<void(Response)>;

  // calibration_dir: where the cameras' calibration files (<id>.yml) are (calibration.dir).
  VideoService(net::io_context& ioc, WsHub& hub, VehicleGateway& gateway,
               const vehicle::core::Clock& clock, vehicle::media::CameraSet& cameras,
               std::string calibration_dir = {});
  ~VideoService();

  void start(const std::vector<vehicle::media::capture::CameraConfig>& cameras,
             const vehicle::sim::camera::SyntheticViewFactory& views,
             vehicle::sim::camera::SyntheticFeed::PoseSource pose);
  // Closes the MJPEG viewers, then stops the camera set (every branch and pipeline); idempotent.
  void stop();

  // GET /video/<id>.mjpg: this request takes over the connection.
  static bool is_stream_request(const Request& req);
  void start_stream(tcp::socket socket, const Request& req);
  // Everything else under /video/ (snapshots, unknown cameras).
  void handle_http(const Request& req, Respond respond);
  // GET /api/v1/cameras, /api/v1/cameras/<id>, /api/v1/cameras/<id>/stats.
  void handle_rest(const Request& req, const std::string& path, Respond respond);

  // POST /api/v1/measure: the caliper (vehicle/measure) on the camera's newest raw frame, or
  // the kept frame frame_seq names (410/404 naming frame_seq when it is not kept), with the
  // camera's published model; the refinement runs on the measuring thread, the answer
  // comes back on the io_context. 400 names the bad field, 404 an unknown camera, 503 a camera
  // without frames.
  void measure(const Request& req, Respond respond);

  // The simulator's camera faults: a lost camera stops sending frames (the watchdog then says
  // so and restarts it, with back-off), a frozen one repeats its last picture. False when the
  // camera is not a synthetic one.
  bool set_camera_fault(const std::string& id, bool lost, bool on);
  [[nodiscard]] bool has_camera(const std::string& id) const { return find(id) != nullptr; }

 private:
  std::shared_ptr<CameraFeed> find(const std::string& id) const;
  // Hangs the plain and the overlay MJPEG branch on the feed's camera; false with error.
  bool attach_mjpeg(const std::shared_ptr<CameraFeed>& feed, std::string& error);
  void snapshot(const Request& req, const std::shared_ptr<CameraFeed>& feed, bool overlay,
                Respond respond);
  // GET /video/<id>/frame.jpg[?seq=N]: a frame the ring still keeps (the newest without seq) as
  // JPEG, so the console shows exactly the frame it measures on; the frame is pinned (kept
  // beyond the ring while among the last frozen ones) for the clicks that follow.
  void kept_frame(const Request& req, const std::shared_ptr<CameraFeed>& feed, Respond respond);
  // The kept frame seq of the camera (its newest for seq 0) into out, or the answer that says
  // why not, naming field: 410 frame_gone, 404 frame_not_found, 503 camera_no_frame.
  static std::optional<Response> find_kept(const Request& req, const std::string& camera,
                                           vehicle::media::FrameBranch* frames, std::uint64_t seq,
                                           const std::string& field,
                                           vehicle::media::capture::FrameRing::Frame& out);
  // Five times a second: does any camera that still sends frames show a frozen picture?
  void watch_pictures();

  net::io_context& ioc_;
  WsHub& hub_;
  CameraCalibration calibration_;
  VehicleGateway& gateway_;
  const vehicle::core::Clock& clock_;
  vehicle::media::CameraSet& cameras_;
  std::vector<std::shared_ptr<CameraFeed>> feeds_;
  std::vector<std::weak_ptr<MjpegSession>> viewers_;  // closed by stop()
  net::steady_timer freeze_timer_;
  std::map<std::string, vehicle::media::capture::FreezeDetector> freeze_;  // by camera id
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
  net::thread_pool measuring_{1};  // POST /api/v1/measure: off the network thread
};

}  // namespace scorpion::server::video
