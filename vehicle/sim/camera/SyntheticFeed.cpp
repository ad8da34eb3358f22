#include "vehicle/sim/camera/SyntheticFeed.hpp"

#include <gst/app/gstappsrc.h>

#include <cstring>
#include <opencv2/core.hpp>

namespace scorpion::vehicle::sim::camera {

SyntheticFeed::SyntheticFeed(std::unique_ptr<SyntheticView> view, PoseSource pose,
                             const core::Clock& clock, int fps)
    : view_(std::move(view)), pose_(std::move(pose)), clock_(clock), fps_(fps) {}

SyntheticFeed::~SyntheticFeed() {
  stop();
}

void SyntheticFeed::start(GstElement* appsrc) {
  if (running_) return;
  appsrc_ = appsrc;
  running_ = true;
  thread_ = std::thread([this] { run(); });
}

void SyntheticFeed::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void SyntheticFeed::run() {
  const std::int64_t period = 1'000'000'000LL / fps_;
  std::int64_t next = clock_.now_mono_ns();
  while (running_) {
    clock_.sleep_until_mono_ns(next);
    next += period;
    // Behind by more than a frame (a slow render): skip ahead rather than burst.
    if (const auto now = clock_.now_mono_ns(); now > next + period) next = now;
    if (!paused_) push_one();
  }
}

void SyntheticFeed::push_one() {
  // The PTS is the pipeline's running time now, as do-timestamp would set it; knowing it
  // before the push is what lets the ground truth be keyed to this frame.
  GstClock* gclock = gst_element_get_clock(appsrc_);
  if (gclock == nullptr) return;  // not PLAYING (starting or restarting): nothing to stamp
  const GstClockTime now = gst_clock_get_time(gclock);
  gst_object_unref(gclock);
  const GstClockTime base = gst_element_get_base_time(appsrc_);
  if (now < base) return;
  const std::uint64_t pts = now - base;

  const auto& in = view_->intrinsics();
  const int stride = (in.width * 3 + 3) & ~3;  // GStreamer's BGR row stride (4-byte aligned)
  const gsize size = static_cast<gsize>(stride) * static_cast<gsize>(in.height);
  GstBuffer* buf = gst_buffer_new_allocate(nullptr, size, nullptr);
  GstMapInfo map;
  if (!gst_buffer_map(buf, &map, GST_MAP_WRITE)) {
    gst_buffer_unref(buf);
    return;
  }
  cv::Mat bgr(in.height, in.width, CV_8UC3, map.data, static_cast<std::size_t>(stride));
  const cv::Mat header = bgr;
  if (frozen_ && !last_.empty() && last_.size() == header.size()) {
    last_.copyTo(header);  // the objects of the frozen picture stay those of its render
  } else {
    sim::TruthPose pose;
    if (!pose_ || !pose_(pose)) pose = sim::TruthPose{};
    view_->render(pose, clock_.now_s(), bgr, objects_);
    // A renderer that allocated its own image after all: copy it into the buffer.
    if (bgr.data != header.data) bgr.copyTo(header);
    // Frozen from this picture on; a healthy camera keeps no copy.
    if (frozen_) {
      header.copyTo(last_);
    } else if (!last_.empty()) {
      last_.release();
    }
  }
  gst_buffer_unmap(buf, &map);

  truth_->record(pts, objects_);

  GST_BUFFER_PTS(buf) = pts;
  GST_BUFFER_DURATION(buf) = GST_SECOND / static_cast<GstClockTime>(fps_);
  if (gst_app_src_push_buffer(GST_APP_SRC(appsrc_), buf) == GST_FLOW_OK) ++pushed_;
}

}  // namespace scorpion::vehicle::sim::camera
