#include "vehicle/media/RtpPush.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "vehicle/media/GstElements.hpp"

namespace scorpion::vehicle::media {

RtpPush::RtpPush(GstElement* pipeline, H264Encoder& encoder, Target target,
                 const std::string& camera, const core::Clock& clock)
    : encoder_(encoder), target_(std::move(target)) {
  if (target_.rtcp_port > 0) {
    try {
      // The server's PLI/FIR go through the encoder's limiter like the WebRTC peers'.
      rtcp_ = std::make_unique<RtcpLink>(
          target_.host, target_.rtcp_port, clock, [this] { return ssrc_.load(); },
          [this] { encoder_.request_keyframe(); });
    } catch (const std::exception& e) {
      throw std::runtime_error("camera '" + camera + "': " + e.what());
    }
  }
  // Ten frames of slack: a stalled network stack drops this stream's oldest frames only.
  GstElement* queue = GstElements::leaky_queue(10);
  // What Janus's RTP mountpoint is told to expect (GstElements::h264_payloader).
  GstElement* pay = GstElements::h264_payloader();
  const std::string port = std::to_string(target_.port);
  // sync=false: frames leave as soon as they are encoded; async=false: the sink never holds up
  // the camera's state changes.
  GstElement* sink = GstElements::make(
      "udpsink",
      GstElements::PropList{
          {"host", target_.host}, {"port", port}, {"sync", "false"}, {"async", "false"}},
      "");
  GstPad* pad = gst_element_get_static_pad(sink, "sink");
  // Lists too: rtph264pay pushes a fragmented (FU-A) frame, a keyframe say, as one list.
  gst_pad_add_probe(
      pad, static_cast<GstPadProbeType>(GST_PAD_PROBE_TYPE_BUFFER | GST_PAD_PROBE_TYPE_BUFFER_LIST),
      &RtpPush::on_rtp, this, nullptr);
  gst_object_unref(pad);
  branch_ = std::make_unique<TeeBranch>(
      pipeline, encoder.tee(), std::vector<GstElement*>{queue, pay, sink},
      "camera '" + camera + "': the RTP push to " + target_.host + ":" + port);
  // A receiver that joins now needs a keyframe to start from.
  encoder_.request_keyframe();
}

RtpPush::~RtpPush() = default;  // the branch unlinks from the encoder's tee, then goes

void RtpPush::count(GstBuffer* packet) {
  packets_.fetch_add(1);
  bytes_.fetch_add(gst_buffer_get_size(packet));
  if (ssrc_.load() != 0) return;
  // RFC 3550 5.1: the SSRC is bytes 8-11 of the fixed header.
  std::array<guint8, 4> b{};
  if (gst_buffer_extract(packet, 8, b.data(), b.size()) == b.size())
    ssrc_ = (static_cast<std::uint32_t>(b[0]) << 24) | (static_cast<std::uint32_t>(b[1]) << 16) |
            (static_cast<std::uint32_t>(b[2]) << 8) | static_cast<std::uint32_t>(b[3]);
}

GstPadProbeReturn RtpPush::on_rtp(GstPad*, GstPadProbeInfo* info, gpointer self) {
  auto* me = static_cast<RtpPush*>(self);
  if ((GST_PAD_PROBE_INFO_TYPE(info) & GST_PAD_PROBE_TYPE_BUFFER_LIST) != 0) {
    GstBufferList* list = GST_PAD_PROBE_INFO_BUFFER_LIST(info);
    const guint n = gst_buffer_list_length(list);
    for (guint i = 0; i < n; ++i) me->count(gst_buffer_list_get(list, i));
  } else if (GstBuffer* b = GST_PAD_PROBE_INFO_BUFFER(info)) {
    me->count(b);
  }
  return GST_PAD_PROBE_OK;
}

}  // namespace scorpion::vehicle::media
