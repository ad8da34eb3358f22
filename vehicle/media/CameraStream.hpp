#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vehicle/core/Clock.hpp"
#include "vehicle/media/CameraBranch.hpp"
#include "vehicle/media/CameraTap.hpp"
#include "vehicle/media/ElementReaper.hpp"
#include "vehicle/media/H264Encoder.hpp"
#include "vehicle/media/RtpPush.hpp"
#include "vehicle/media/record/Recorder.hpp"
#include "vehicle/media/webrtc/WebRtcFanout.hpp"

namespace scorpion::vehicle::media {

// What leaves one camera as H.264: its encoder (built when the first viewer, recording or RTP
// push needs it, so a camera nobody watches over WebRTC costs no x264 time), its WebRTC
// viewers, at most one recording and at most one RTP push to a topside media server. Not
// thread-safe: one owner thread (the server's network thread).
class CameraStream : public CameraBranch {
 public:
  CameraStream(CameraTap tap, const core::Clock& clock, ElementReaper& reaper,
               std::vector<std::string> ice_addresses);
  ~CameraStream() override;

  [[nodiscard]] const CameraTap& tap() const { return tap_; }
  // The encoder and fanout, created on first use; throws when an element is missing.
  webrtc::WebRtcFanout& fanout();
  [[nodiscard]] const webrtc::WebRtcFanout* fanout_if_any() const { return fanout_.get(); }
  [[nodiscard]] const H264Encoder* encoder_if_any() const { return encoder_.get(); }

  // Starts a recording into path; throws when an element is missing.
  record::Recorder& start_recording(const std::string& path, record::Recorder::OnError on_error);
  [[nodiscard]] record::Recorder* recorder() const { return recorder_.get(); }
  // Pushes the H.264 as RTP to target (replacing an earlier push); throws when an element is
  // missing.
  RtpPush& start_rtp_push(const RtpPush::Target& target);
  void stop_rtp_push() { rtp_push_.reset(); }
  [[nodiscard]] RtpPush* rtp_push() const { return rtp_push_.get(); }
  // Hands the recorder over to be stopped off this thread (stopping waits for the muxer).
  std::unique_ptr<record::Recorder> take_recorder() { return std::move(recorder_); }

 private:
  H264Encoder& encoder();

  CameraTap tap_;
  const core::Clock& clock_;
  ElementReaper& reaper_;
  std::vector<std::string> ice_;
  std::unique_ptr<H264Encoder> encoder_;
  std::unique_ptr<webrtc::WebRtcFanout> fanout_;
  std::unique_ptr<record::Recorder> recorder_;
  std::unique_ptr<RtpPush> rtp_push_;
};

}  // namespace scorpion::vehicle::media
