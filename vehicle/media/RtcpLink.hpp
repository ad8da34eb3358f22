#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "vehicle/core/Clock.hpp"
#include "vehicle/media/RtcpFeedback.hpp"

namespace scorpion::vehicle::media {

// The RTCP side of an RTP push to a media server: Janus's streaming plugin sends its viewers'
// keyframe requests (PLI/FIR) to whoever last sent a packet to the mountpoint's RTCP port, so
// this sends a small report there every second (again after a Janus restart) from its own UDP
// socket and turns the PLI/FIR that come back into on_keyframe calls. One thread of its own;
// a send or receive error is counted and reported, never fatal.
class RtcpLink {
 public:
  struct Counters {
    std::uint64_t reports_sent = 0;
    std::uint64_t datagrams = 0;  // received from the server
    std::uint64_t pli = 0;
    std::uint64_t fir = 0;
    std::uint64_t keyframe_requests = 0;  // new requests passed on (before the encoder's limiter)
    std::uint64_t malformed = 0;
    std::string error;  // the last send/receive/parse problem, "" when none
  };
  using OnKeyframe = std::function<void()>;
  // The SSRC of the RTP stream, 0 while no packet has gone yet (no report is sent until then).
  using SsrcSource = std::function<std::uint32_t()>;

  // Resolves host and opens the socket (throws std::runtime_error naming host:port and why),
  // then starts the thread.
  RtcpLink(const std::string& host, int port, const core::Clock& clock, SsrcSource ssrc,
           OnKeyframe on_keyframe);
  ~RtcpLink();
  RtcpLink(const RtcpLink&) = delete;
  RtcpLink& operator=(const RtcpLink&) = delete;

  [[nodiscard]] Counters counters() const;
  // The port this side sends from and receives on.
  [[nodiscard]] int local_port() const { return local_port_; }

 private:
  void run();
  void send_report(std::uint32_t ssrc);
  void receive();
  void note_error(const std::string& what);

  const core::Clock& clock_;
  SsrcSource ssrc_;
  OnKeyframe on_keyframe_;
  std::string where_;
  int fd_ = -1;
  int local_port_ = 0;
  RtcpFeedback feedback_;  // the thread's own
  mutable std::mutex mutex_;
  Counters counters_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace scorpion::vehicle::media
