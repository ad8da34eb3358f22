#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <string>

#include "server/Net.hpp"
#include "server/video/CameraFeed.hpp"
#include "vehicle/core/Clock.hpp"

namespace scorpion::server::video {

// One MJPEG viewer (GET /video/<id>.mjpg): multipart/x-mixed-replace, one JPEG part at a time.
// The uStreamer rule: the next part goes out when the previous write has finished, and it is
// whatever JPEG is newest then; a slow client skips frames (counted), never builds a queue and
// never slows the others. The socket's send buffer is capped, or the kernel's buffer would be
// the queue. Owns itself (shared_from_this); runs on the socket's strand.
class MjpegSession : public std::enable_shared_from_this<MjpegSession> {
 public:
  static constexpr const char* kBoundary = "scorpionframe";
  // Small on purpose: the kernel holds about twice this, and whatever it holds is a queue of
  // old frames for a slow client (16 KiB still moves 16 MB/s at a 2 ms tether RTT).
  static constexpr int kSendBufferBytes = 16 * 1024;
  // A viewer that takes no bytes for this long is gone (or stuck): it is closed, so it
  // does not keep the encoder running.
  static constexpr std::chrono::seconds kWriteTimeout{10};

  MjpegSession(tcp::socket&& socket, std::shared_ptr<CameraFeed> feed, bool overlay,
               std::string peer, const vehicle::core::Clock& clock);
  ~MjpegSession();
  void run(const Request& req);
  // Server shutdown: closes the viewer's socket on its strand (thread-safe).
  void shutdown();

 private:
  void pump();
  void on_write(error_code ec, std::size_t n);
  void do_read();
  void close();
  void arm_write_timer();

  tcp::socket socket_;
  net::steady_timer write_timer_;
  std::shared_ptr<CameraFeed> feed_;
  bool overlay_;
  const vehicle::core::Clock& clock_;
  std::shared_ptr<CameraFeed::Client> client_;
  std::string head_;
  std::shared_ptr<const std::string> jpeg_;
  std::uint64_t last_n_ = 0;
  std::int64_t started_mono_ns_ = 0;
  std::array<char, 512> rx_{};
  bool writing_ = false;
  bool waiting_ = false;
  bool closed_ = false;
};

}  // namespace scorpion::server::video
