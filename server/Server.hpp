#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "server/Net.hpp"
#include "server/PilotHandover.hpp"
#include "server/RestApi.hpp"
#include "server/ServerConfig.hpp"
#include "server/StaticFiles.hpp"
#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"
#include "server/auth/AuthService.hpp"
#include "server/faults/FaultService.hpp"
#include "server/janus/JanusService.hpp"
#include "server/manipulator/ManipulatorService.hpp"
#include "server/missionlog/MissionLogService.hpp"
#include "server/perception/PerceptionService.hpp"
#include "server/photosphere/PhotosphereService.hpp"
#include "server/recording/RecordingService.hpp"
#include "server/video/VideoService.hpp"
#include "server/webrtc/WebRtcService.hpp"

namespace scorpion::server {

// The network side of scorpiond: listener, HTTP sessions, REST, WebSocket hub. Runs on the
// io_context's one thread; it reaches the control loop only through the VehicleGateway.
class HttpSession;

class Server {
 public:
  Server(net::io_context& ioc, const ServerConfig& cfg, vehicle::control::ControlLoop& loop,
         const vehicle::core::Clock& clock);

  // Binds and listens; throws std::runtime_error naming the address when that fails.
  void start();
  // Ends everything in order, on the network thread: no new connections, every connection
  // closed (WebSocket, HTTP, MJPEG, downloads), WebRTC peers removed and reaped, recordings
  // closed, pipelines at NULL with their threads joined, timers cancelled. Afterwards only the
  // closing sockets' handlers are queued: run the io_context until it runs out of work.
  void shutdown();
  [[nodiscard]] unsigned short port() const { return port_; }

  void handle_http(const Request& req, RestApi::Respond respond);
  void start_websocket(tcp::socket socket, Request req);
  // GET /video/<camera>.mjpg and recording downloads take over their connection (see
  // video::VideoService, recording::DownloadSession).
  [[nodiscard]] static bool is_stream_request(const Request& req) {
    return video::VideoService::is_stream_request(req) ||
           recording::RecordingService::is_download_request(req);
  }
  void start_stream(tcp::socket socket, const Request& req);
  // A refusal for a request (HTTP, stream or /ws upgrade) its sender may not make (auth).
  [[nodiscard]] std::optional<Response> refuse(const Request& req);
  // 503 naming the limit when server.max_clients /ws sessions are open already.
  [[nodiscard]] std::optional<Response> refuse_websocket(const Request& req) const;
  video::VideoService& video() { return video_; }
  perception::PerceptionService& perception() { return perception_; }
  janus::JanusService& janus() { return janus_; }

 private:
  void do_accept();
  void start_http(tcp::socket socket);

  net::io_context& ioc_;
  const ServerConfig& cfg_;
  tcp::acceptor acceptor_;
  VehicleGateway gateway_;
  WsHub hub_;
  PilotHandover handover_;  // requests to pilot, grants and denials
  // Every camera and its branches; MJPEG (video_), WebRTC and recording consume it.
  vehicle::media::CameraSet cameras_;
  video::VideoService video_;
  perception::PerceptionService perception_;  // after the cameras: its workers go first
  webrtc::WebRtcService webrtc_;
  recording::RecordingService recordings_;
  auth::AuthService auth_;                        // logins, and who may make which request
  manipulator::ManipulatorService manipulators_;  // its own 100 Hz thread
  faults::FaultService faults_;                   // the simulator's instructor tools
  janus::JanusService janus_;                     // RTP to the topside Janus; its own thread
  photosphere::PhotosphereService photosphere_;
  missionlog::MissionLogService missionlog_;  // a folder per dive: telemetry, events   // the
                                              // sweep, and stitching on its own thread
  RestApi rest_;
  StaticFiles files_;
  StaticFiles janus_js_;  // Debian's libjs-janus-gateway, served from this origin
  StaticFiles three_js_;  // three.js from npm (web/node_modules/three/build), at /vendor/three/
  unsigned short port_ = 0;
  std::uint64_t next_session_ = 1;
  std::vector<std::weak_ptr<HttpSession>> http_;  // closed by shutdown()
};

}  // namespace scorpion::server
