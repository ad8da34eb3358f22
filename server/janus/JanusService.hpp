#pragma once

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "server/janus/JanusConfig.hpp"
#include "server/janus/JanusMountpoints.hpp"
#include "server/janus/JanusTransport.hpp"
#include "vehicle/core/Clock.hpp"
#include "vehicle/media/CameraSet.hpp"

namespace scorpion::server::janus {

// The cameras pushed to the topside Janus (docs/scale-out.md): an RTP push off each configured
// camera's one encoder, and JanusMountpoints on a thread of its own (Janus's HTTP API may be
// slow or away; neither the network thread nor the control loop ever waits for it). GET
// /api/v1/janus tells the consoles whether and where to watch through it. start() and stop()
// on the network thread.
class JanusService {
 public:
  JanusService(vehicle::media::CameraSet& cameras, const vehicle::core::Clock& clock,
               JanusConfig cfg);
  ~JanusService();  // stop()

  // Starts the pushes (the cameras must exist) and the API thread; nothing when not configured.
  void start();
  // Destroys the mountpoints (bounded by the request timeout), ends the thread and the pushes.
  // Before the cameras' streams end. Idempotent.
  void stop();
  [[nodiscard]] nlohmann::json status_json() const;

 private:
  void run();

  vehicle::media::CameraSet& cameras_;
  const vehicle::core::Clock& clock_;
  JanusConfig cfg_;
  std::string rtp_host_;
  std::map<std::string, std::string> push_errors_;  // camera -> why it is not pushed
  std::map<std::string, vehicle::media::RtpPush*> pushes_;
  std::unique_ptr<JanusTransport> transport_;
  std::unique_ptr<JanusMountpoints> mounts_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace scorpion::server::janus
