#include "vehicle/media/capture/CameraPipeline.hpp"

#include <gst/video/video.h>

#include <iostream>
#include <stdexcept>

#include "vehicle/media/FrameStamp.hpp"
#include "vehicle/media/GstElements.hpp"
#include "vehicle/media/capture/CameraHints.hpp"
#include "vehicle/media/capture/FrameSignature.hpp"
#include "vehicle/media/capture/MappedI420.hpp"

namespace scorpion::vehicle::media::capture {

namespace {

GstElement* child(GstElement* bin, const char* name) {
  GstElement* e = gst_bin_get_by_name(GST_BIN(bin), name);
  if (e != nullptr) gst_object_unref(e);  // the bin keeps it alive as long as we do
  return e;
}

}  // namespace

CameraPipeline::CameraPipeline(CameraConfig cfg, const core::Clock& clock,
                               std::unique_ptr<sim::camera::SyntheticFeed> feed,
                               FrameWatchdog::Config watchdog)
    : cfg_(std::move(cfg)),
      clock_(clock),
      feed_(std::move(feed)),
      watchdog_(watchdog),
      watchdog_cfg_(watchdog) {
  if (const auto p = cfg_.problems(); !p.empty()) {
    std::string all;
    for (const auto& s : p) all += (all.empty() ? "" : "; ") + s;
    throw std::runtime_error(all);
  }
  if (cfg_.kind == CameraKind::kSynthetic && !feed_) {
    throw std::runtime_error("camera '" + cfg_.id +
                             "': kind synthetic needs the simulator's renderer "
                             "(vehicle/sim/render), which this build does not provide; "
                             "configure the camera with kind test, v4l2, libcamera, file, rtsp "
                             "or rtp instead");
  }
  intrinsics_ = cfg_.intrinsics();
  desc_ = PipelineDescription::for_camera(cfg_);
  GstElements::ensure_init();
  pipeline_ = gst_pipeline_new(("camera-" + cfg_.id).c_str());
  gst_object_ref_sink(pipeline_);
  try {
    build();
  } catch (const std::exception& e) {
    gst_object_unref(pipeline_);
    pipeline_ = nullptr;
    throw std::runtime_error(where() + ": cannot build its GStreamer pipeline: " + e.what());
  }
  raw_tee_ = child(pipeline_, "raw_tee");
  h264_tee_ = desc_.h264_source ? child(pipeline_, "h264_tee") : nullptr;
  jpeg_tee_ = desc_.jpeg_source ? child(pipeline_, "jpeg_tee") : nullptr;
  GstPad* tee_sink = gst_element_get_static_pad(raw_tee_, "sink");
  gst_pad_add_probe(tee_sink, GST_PAD_PROBE_TYPE_BUFFER, &CameraPipeline::on_raw_buffer, this,
                    nullptr);
  gst_object_unref(tee_sink);
}

struct CameraPipeline::DynamicLink {
  GstElement* target;
  std::string caps_prefix;
};

void CameraPipeline::build() {
  GstElement* previous = nullptr;
  for (const auto& spec : desc_.elements) {
    GstElement* e = GstElements::make(spec.factory, spec.props, spec.name);
    gst_bin_add(GST_BIN(pipeline_), e);
    GstElement* from = spec.after.empty() ? previous : child(pipeline_, spec.after.c_str());
    if (!spec.dynamic_caps.empty()) {
      auto& link = dynamic_links_.emplace_back(new DynamicLink{e, spec.dynamic_caps});
      g_signal_connect(from, "pad-added", G_CALLBACK(&CameraPipeline::on_dynamic_pad), link.get());
    } else if (from != nullptr && !gst_element_link(from, e)) {
      throw std::runtime_error(std::string(GST_ELEMENT_NAME(from)) + " ! " + spec.name +
                               " does not link (their caps)");
    }
    previous = e;
  }
}

void CameraPipeline::on_dynamic_pad(GstElement*, GstPad* pad, gpointer data) {
  const auto* link = static_cast<const DynamicLink*>(data);
  GstCaps* caps = gst_pad_get_current_caps(pad);
  if (caps == nullptr) caps = gst_pad_query_caps(pad, nullptr);
  const std::string type = gst_structure_get_name(gst_caps_get_structure(caps, 0));
  gst_caps_unref(caps);
  if (type.rfind(link->caps_prefix, 0) != 0) return;
  GstPad* sink = gst_element_get_static_pad(link->target, "sink");
  if (!gst_pad_is_linked(sink)) gst_pad_link(pad, sink);
  gst_object_unref(sink);
}

CameraPipeline::~CameraPipeline() {
  stop();
  if (pipeline_ != nullptr) gst_object_unref(pipeline_);
}

std::string CameraPipeline::where() const {
  return CameraHints::where(cfg_);
}

std::string CameraPipeline::hint() const {
  return CameraHints::hint(cfg_);
}

std::int64_t CameraPipeline::capture_time_mono(GstBuffer* buf) const {
  const std::int64_t now = clock_.now_mono_ns();
  const GstClockTime pts = GST_BUFFER_PTS(buf);
  GstClock* c = gst_element_get_clock(pipeline_);
  if (c == nullptr || !GST_CLOCK_TIME_IS_VALID(pts)) {
    if (c != nullptr) gst_object_unref(c);
    return now;
  }
  const GstClockTime t = gst_clock_get_time(c);
  gst_object_unref(c);
  const GstClockTime base = gst_element_get_base_time(pipeline_);
  // A live source's PTS is the running time it captured at: the age is how long ago that was.
  if (t < base || t - base < pts) return now;
  return now - static_cast<std::int64_t>((t - base) - pts);
}

GstPadProbeReturn CameraPipeline::on_raw_buffer(GstPad* pad, GstPadProbeInfo* info, gpointer user) {
  auto* self = static_cast<CameraPipeline*>(user);
  GstBuffer* buf = GST_PAD_PROBE_INFO_BUFFER(info);
  image::FrameInfo fi;
  fi.seq = ++self->seq_;
  fi.pts_ns = GST_BUFFER_PTS_IS_VALID(buf) ? GST_BUFFER_PTS(buf) : 0;
  fi.t_capture_mono_ns = self->capture_time_mono(buf);
  fi.t_capture_utc_us =
      self->clock_.now_utc_us() - (self->clock_.now_mono_ns() - fi.t_capture_mono_ns) / 1000;
  FrameIndex::Record rec;
  rec.info = fi;
  if (self->desc_.stamps_frames) {
    buf = gst_buffer_make_writable(buf);
    GST_PAD_PROBE_INFO_DATA(info) = buf;
    GST_BUFFER_OFFSET(buf) = fi.seq;
    MappedI420 m(pad, buf);
    if (m.ok()) {
      const auto v = m.view();
      self->store_signature(FrameSignature::of(v));  // before the stamp changes every frame
      if (self->cfg_.stamp_capture_time) {
        FrameStamp::capture_time().draw(v, static_cast<std::uint32_t>(fi.t_capture_utc_us / 1000));
      } else {
        FrameStamp::seq().draw(v, static_cast<std::uint32_t>(fi.seq));
      }
    }
  } else {
    MappedI420 m(pad, buf, GST_MAP_READ);
    if (m.ok()) self->store_signature(FrameSignature::of(m.view()));
  }
  self->index_.add(rec);
  ++self->captured_;
  self->last_frame_ns_ = self->clock_.now_mono_ns();
  return GST_PAD_PROBE_OK;
}

void CameraPipeline::store_signature(const FrameSignature& s) {
  texture_ = s.texture;
  signature_ = s.hash;
}

std::vector<image::Detection> CameraPipeline::overlay_detections(std::uint64_t pts_ns) {
  const auto rec = index_.find(pts_ns);
  if (!rec) return {};
  if (!rec->detections.empty()) return rec->detections;
  const std::lock_guard lock(newest_mu_);
  constexpr std::int64_t kNewestMaxAgeNs = 500'000'000;
  if (rec->info.t_capture_mono_ns - newest_frame_.t_capture_mono_ns < kNewestMaxAgeNs) {
    return newest_;
  }
  return {};
}

void CameraPipeline::set_detections(const image::FrameInfo& frame,
                                    std::vector<image::Detection> detections) {
  index_.set_detections(frame.pts_ns, detections);
  const std::lock_guard lock(newest_mu_);
  newest_frame_ = frame;
  newest_ = std::move(detections);
}

std::shared_ptr<const sim::camera::GroundTruthLog> CameraPipeline::truth() const {
  return feed_ ? feed_->truth() : nullptr;
}

CameraPipeline::Counters CameraPipeline::counters() const {
  Counters c;
  c.captured = captured_;
  c.playing = playing_;
  const std::lock_guard lock(err_mu_);
  c.restarts = restarts_;
  c.stalled = stalled_;
  c.last_error = last_error_;
  return c;
}

void CameraPipeline::emit(Event::Kind kind, std::string code, std::string message) {
  if (kind == Event::Kind::kError || kind == Event::Kind::kStalled) {
    const std::lock_guard lock(err_mu_);
    last_error_ = message;
  }
  if (on_event_) on_event_(Event{kind, std::move(code), std::move(message)});
}

void CameraPipeline::start() {
  if (running_.exchange(true)) return;
  if (feed_) {
    feed_->start(child(pipeline_, "src"));
  }
  supervisor_ = std::thread([this] { supervise(); });
}

void CameraPipeline::stop() {
  if (!running_.exchange(false)) return;
  if (feed_) feed_->stop();
  if (supervisor_.joinable()) supervisor_.join();
}

bool CameraPipeline::play() {
  index_.clear();
  if (feed_) feed_->truth()->clear();
  const auto now = clock_.now_mono_ns();
  if (gst_element_set_state(pipeline_, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE) {
    // The reason is on the bus (the device could not be opened, ...).
    std::string why = "the pipeline refused to start";
    GstBus* bus = gst_element_get_bus(pipeline_);
    if (GstMessage* m = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR)) {
      GError* err = nullptr;
      gst_message_parse_error(m, &err, nullptr);
      if (err != nullptr) {
        why = err->message;
        g_error_free(err);
      }
      gst_message_unref(m);
    }
    gst_object_unref(bus);
    halt();
    watchdog_.start_failed(now);
    // The same failure on every retry is reported once, not every back-off period.
    if (why != last_start_error_) {
      last_start_error_ = why;
      emit(Event::Kind::kError, "camera_error",
           where() + " cannot start: " + why + "; " + hint() + ". Retrying with back-off");
    }
    return false;
  }
  watchdog_.started(now);
  playing_ = true;
  return true;
}

void CameraPipeline::halt() {
  gst_element_set_state(pipeline_, GST_STATE_NULL);
  playing_ = false;
  GstBus* bus = gst_element_get_bus(pipeline_);
  gst_bus_set_flushing(bus, TRUE);  // messages of the stopped run are stale
  gst_bus_set_flushing(bus, FALSE);
  gst_object_unref(bus);
}

void CameraPipeline::supervise() {
  GstBus* bus = gst_element_get_bus(pipeline_);
  bool reported_playing = play();
  if (reported_playing) emit(Event::Kind::kPlaying, "camera_playing", where() + " is playing");
  std::int64_t seen_frame_ns = 0;
  std::string last_error_text;
  while (running_) {
    GstMessage* m = gst_bus_timed_pop_filtered(
        bus, 100 * GST_MSECOND,
        static_cast<GstMessageType>(GST_MESSAGE_ERROR | GST_MESSAGE_EOS | GST_MESSAGE_WARNING));
    const auto now = clock_.now_mono_ns();
    if (m != nullptr) {
      if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR) {
        GError* err = nullptr;
        gchar* dbg = nullptr;
        gst_message_parse_error(m, &err, &dbg);
        const std::string text = err != nullptr ? err->message : "unknown error";
        if (err != nullptr) g_error_free(err);
        g_free(dbg);
        halt();
        watchdog_.start_failed(now);
        // The same failure on every retry is reported once, not every back-off period.
        if (text != last_error_text) {
          emit(Event::Kind::kError, "camera_error",
               where() + " failed: " + text + "; " + hint() + ". Retrying with back-off");
          last_error_text = text;
        }
      } else if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_EOS) {
        if (cfg_.kind == CameraKind::kFile) {
          halt();  // a recording replays from the start
          play();
        }
        // Any other source that ends is silent from now: the watchdog restarts it.
      } else {
        GError* err = nullptr;
        gst_message_parse_warning(m, &err, nullptr);
        if (err != nullptr) {
          std::cerr << "scorpiond: " << where() << ": GStreamer warning: " << err->message
                    << std::endl;
          g_error_free(err);
        }
      }
      gst_message_unref(m);
    }
    if (const auto lf = last_frame_ns_.load(); lf > seen_frame_ns) {
      seen_frame_ns = lf;
      const bool was_stalled = watchdog_.stalled();
      watchdog_.frame(lf);
      if (was_stalled && !watchdog_.stalled()) {
        last_error_text.clear();
        last_start_error_.clear();
        {
          const std::lock_guard lock(err_mu_);
          stalled_ = false;
          last_error_.clear();
        }
        emit(Event::Kind::kRecovered, "camera_recovered", where() + " delivers frames again");
      }
    }
    switch (watchdog_.check(now)) {
      case FrameWatchdog::Action::kNone:
        break;
      case FrameWatchdog::Action::kReportStall: {
        const std::lock_guard lock(err_mu_);
        stalled_ = true;
        restarts_ = watchdog_.restarts();
      }
        emit(Event::Kind::kStalled, "camera_stalled",
             where() + " delivered no frame for " +
                 std::to_string(static_cast<double>(watchdog_cfg_.stall_ns) * 1e-9).substr(0, 3) +
                 " s; restarting it (" + hint() + ")");
        halt();
        play();
        break;
      case FrameWatchdog::Action::kRestart: {
        {
          const std::lock_guard lock(err_mu_);
          stalled_ = true;
          restarts_ = watchdog_.restarts();
        }
        halt();
        play();
        break;
      }
    }
  }
  gst_object_unref(bus);
  halt();
}

}  // namespace scorpion::vehicle::media::capture
