#pragma once

#include <gst/gst.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "vehicle/core/Clock.hpp"
#include "vehicle/media/H264Encoder.hpp"
#include "vehicle/media/RtcpLink.hpp"
#include "vehicle/media/TeeBranch.hpp"

namespace scorpion::vehicle::media {

// A camera's H.264 pushed as plain RTP to a media server on the topside (Janus's streaming
// plugin, docs/scale-out.md), so a hundred viewers cost the vehicle one UDP stream:
//   encoder tee ! queue leaky ! rtph264pay pt=96 ! udpsink host:port
// The encoder is the camera's one (shared with WebRTC and recording, never a second encode);
// timestamp-offset 0 keeps the RTP time on the frame's PTS, as for the WebRTC peers, so the
// detections' rtp_ts still match the frames a viewer receives. With an RTCP port the server's
// PLI/FIR come back through an RtcpLink and ask the encoder for a keyframe.
class RtpPush {
 public:
  struct Target {
    std::string host;
    int port = 0;
    int rtcp_port = 0;  // the server's RTCP port for this stream; 0 = no keyframe feedback
  };
  // Builds and starts the branch inside the camera's (playing) pipeline; throws naming the
  // camera and the element (or the RTCP socket) when it cannot.
  RtpPush(GstElement* pipeline, H264Encoder& encoder, Target target, const std::string& camera,
          const core::Clock& clock);
  ~RtpPush();
  RtpPush(const RtpPush&) = delete;
  RtpPush& operator=(const RtpPush&) = delete;

  [[nodiscard]] const Target& target() const { return target_; }
  // Asks the shared encoder for a keyframe (rate-limited there, like the WebRTC peers'). Any
  // thread.
  void request_keyframe() { encoder_.request_keyframe(); }
  [[nodiscard]] std::uint64_t packets() const { return packets_.load(); }
  [[nodiscard]] std::uint64_t bytes() const { return bytes_.load(); }
  // The RTP stream's SSRC (rtph264pay picks it), 0 until the first packet.
  [[nodiscard]] std::uint32_t ssrc() const { return ssrc_.load(); }
  // The keyframe feedback from the server; nullptr without an RTCP port.
  [[nodiscard]] const RtcpLink* rtcp() const { return rtcp_.get(); }

 private:
  void count(GstBuffer* packet);
  static GstPadProbeReturn on_rtp(GstPad* pad, GstPadProbeInfo* info, gpointer self);

  H264Encoder& encoder_;
  Target target_;
  std::atomic<std::uint64_t> packets_{0};
  std::atomic<std::uint64_t> bytes_{0};
  std::atomic<std::uint32_t> ssrc_{0};
  std::unique_ptr<RtcpLink> rtcp_;  // before the branch: it goes after the branch stops
  std::unique_ptr<TeeBranch> branch_;
};

}  // namespace scorpion::vehicle::media
