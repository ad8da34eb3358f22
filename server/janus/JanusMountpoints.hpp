#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "server/janus/JanusConfig.hpp"
#include "server/janus/JanusTransport.hpp"
#include "server/janus/RetryBackoff.hpp"

namespace scorpion::server::janus {

// scorpiond's side of the topside Janus, as a state machine stepped on one thread with an
// injected time: opens a session and a streaming-plugin handle, creates one RTP mountpoint
// per camera (replacing one a crashed scorpiond left behind), then polls each mountpoint's
// viewers; a viewer more asks that camera for a keyframe (Janus forwards no PLI to a plain RTP
// source). Janus down, restarted or answering errors: the state says why, and it connects
// again with a back-off. shutdown() destroys the mountpoints and the session.
class JanusMountpoints {
 public:
  using OnViewerJoined = std::function<void(const std::string& camera)>;
  struct Mount {
    std::string camera;
    int port = 0;
    int rtcp_port = 0;
    std::uint64_t mountpoint = 0;
    bool created = false;
    int viewers = 0;
    double media_age_ms = -1;  // since Janus last received RTP on it; -1 = never
    std::uint64_t viewer_joins = 0;
    std::string error;  // why it is not created, "" when fine
  };
  struct Status {
    std::string state = "connecting";  // connecting, up, down
    std::string error;                 // why down, "" when up
    std::vector<Mount> mounts;
  };

  JanusMountpoints(JanusTransport& transport, const JanusConfig& cfg, OnViewerJoined on_join,
                   std::int64_t poll_ns = 500'000'000);

  // Does what is due at now (connect, retry, poll); blocks for the requests it makes.
  void step(std::int64_t now_ns);
  // Destroys the mountpoints it created and the session (best effort: Janus may be down).
  void shutdown();
  [[nodiscard]] Status status() const;

 private:
  JanusTransport::Result post(const std::string& path, const nlohmann::json& body);
  std::string next_transaction();
  bool connect();  // false: went down (status says why)
  bool create_mount(Mount& m);
  void poll();
  void go_down(const std::string& why);

  JanusTransport& transport_;
  JanusConfig cfg_;
  OnViewerJoined on_join_;
  std::int64_t poll_ns_;
  RetryBackoff backoff_;
  std::int64_t now_ns_ = 0;
  std::int64_t next_poll_ns_ = 0;
  std::uint64_t session_ = 0;
  std::uint64_t handle_ = 0;
  std::uint64_t transactions_ = 0;
  mutable std::mutex mutex_;  // status_ is read from the network thread
  Status status_;
};

}  // namespace scorpion::server::janus
