#include "vehicle/media/CameraStream.hpp"

namespace scorpion::vehicle::media {

CameraStream::CameraStream(CameraTap tap, const core::Clock& clock, ElementReaper& reaper,
                           std::vector<std::string> ice_addresses)
    : tap_(std::move(tap)), clock_(clock), reaper_(reaper), ice_(std::move(ice_addresses)) {}

CameraStream::~CameraStream() {
  recorder_.reset();  // stops and closes the file
  rtp_push_.reset();
  fanout_.reset();  // removes every peer, waits for the reaper
  encoder_.reset();
}

H264Encoder& CameraStream::encoder() {
  if (!encoder_) encoder_ = std::make_unique<H264Encoder>(tap_, clock_);
  return *encoder_;
}

webrtc::WebRtcFanout& CameraStream::fanout() {
  if (!fanout_)
    fanout_ = std::make_unique<webrtc::WebRtcFanout>(tap_.pipeline, encoder(), reaper_, ice_);
  return *fanout_;
}

RtpPush& CameraStream::start_rtp_push(const RtpPush::Target& target) {
  rtp_push_.reset();
  rtp_push_ = std::make_unique<RtpPush>(tap_.pipeline, encoder(), target, tap_.id, clock_);
  return *rtp_push_;
}

record::Recorder& CameraStream::start_recording(const std::string& path,
                                                record::Recorder::OnError on_error) {
  recorder_ = std::make_unique<record::Recorder>(tap_.id, path, tap_.pipeline, encoder(), clock_,
                                                 std::move(on_error));
  return *recorder_;
}

}  // namespace scorpion::vehicle::media
