#include "vehicle/media/RtpPush.hpp"

#include <string>
#include <vector>

#include "vehicle/media/GstElements.hpp"

namespace scorpion::vehicle::media {

RtpPush::RtpPush(GstElement* pipeline, H264Encoder& encoder, Target target,
                 const std::string& camera)
    : encoder_(encoder), target_(std::move(target)) {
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

GstPadProbeReturn RtpPush::on_rtp(GstPad*, GstPadProbeInfo* info, gpointer self) {
  auto* me = static_cast<RtpPush*>(self);
  if ((GST_PAD_PROBE_INFO_TYPE(info) & GST_PAD_PROBE_TYPE_BUFFER_LIST) != 0) {
    GstBufferList* list = GST_PAD_PROBE_INFO_BUFFER_LIST(info);
    const guint n = gst_buffer_list_length(list);
    for (guint i = 0; i < n; ++i) {
      me->packets_.fetch_add(1);
      me->bytes_.fetch_add(gst_buffer_get_size(gst_buffer_list_get(list, i)));
    }
  } else if (GstBuffer* b = GST_PAD_PROBE_INFO_BUFFER(info)) {
    me->packets_.fetch_add(1);
    me->bytes_.fetch_add(gst_buffer_get_size(b));
  }
  return GST_PAD_PROBE_OK;
}

}  // namespace scorpion::vehicle::media
