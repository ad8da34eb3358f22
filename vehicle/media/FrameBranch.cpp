#include "vehicle/media/FrameBranch.hpp"

#include <gst/app/gstappsink.h>

#include <vector>

#include "vehicle/media/GstElements.hpp"
#include "vehicle/media/capture/SampleImage.hpp"

namespace scorpion::vehicle::media {

FrameBranch::FrameBranch(capture::CameraPipeline& camera) : camera_(camera) {
  GstElement* queue = GstElements::leaky_queue(1);
  GstElement* sink = GstElements::newest_sample_sink(&FrameBranch::on_sample, this);
  branch_ = std::make_unique<TeeBranch>(camera_.pipeline(), camera_.raw_tee(),
                                        std::vector<GstElement*>{queue, sink},
                                        "camera '" + camera_.id() + "': the frame branch");
}

void FrameBranch::set_consumer(Consumer c) {
  const std::lock_guard lock(mu_);
  consumer_ = std::move(c);
}

GstFlowReturn FrameBranch::on_sample(GstElement* sink, gpointer user) {
  auto* self = static_cast<FrameBranch*>(user);
  GstSample* s = gst_app_sink_pull_sample(GST_APP_SINK(sink));
  if (s == nullptr) return GST_FLOW_OK;
  GstBuffer* buf = gst_sample_get_buffer(s);
  image::FrameInfo fi;
  if (buf != nullptr) {
    if (auto f = self->camera_.frame_for_pts(GST_BUFFER_PTS(buf))) fi = *f;
  }
  // One copy of the pixels, shared by the ring and the consumer (the sample goes back at once).
  cv::Mat i420;
  if (capture::SampleImage::to_i420(s, i420) && fi.seq > 0) self->ring_.push(i420, fi);
  {
    // Called under the lock so that removing the consumer waits for this call to end.
    const std::lock_guard lock(self->mu_);
    if (self->consumer_ && !i420.empty()) self->consumer_(fi, i420, self->camera_.intrinsics());
  }
  self->latest_.publish(s, fi);  // takes the sample's reference
  return GST_FLOW_OK;
}

}  // namespace scorpion::vehicle::media
