#pragma once

#include <gst/gst.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "vehicle/core/Clock.hpp"
#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/image/Detection.hpp"
#include "vehicle/media/CameraTap.hpp"
#include "vehicle/media/capture/CameraConfig.hpp"
#include "vehicle/media/capture/FrameIndex.hpp"
#include "vehicle/media/capture/FrameSignature.hpp"
#include "vehicle/media/capture/FrameWatchdog.hpp"
#include "vehicle/media/capture/PipelineDescription.hpp"
#include "vehicle/sim/camera/SyntheticFeed.hpp"

namespace scorpion::vehicle::media::capture {

// One camera: a GStreamer pipeline from its source to a raw I420 tee that every consumer
// branches from (the frame branch for perception, MJPEG and its burned-in overlay variant,
// H.264 for WebRTC and recording: each a branch the camera set attaches), supervised by a
// thread of its own that handles the bus and the frame watchdog. Nothing here blocks the
// caller: a camera that fails or stalls is restarted with back-off on its own thread, and the
// other camera and the control loop never wait.
//
// Frame identity: every buffer that reaches raw_tee gets the next seq (1, 2, ...; it keeps
// rising across restarts) and its capture time; branches find both from the buffer's PTS with
// frame_for_pts() (encoders keep the PTS; the PTS restarts from 0 after a restart, and the
// index is cleared then). image::FrameInfo::rtp_ts() is the 90 kHz RTP time of that PTS.
class CameraPipeline {
 public:
  struct Event {
    enum class Kind { kPlaying, kError, kStalled, kRecovered };
    Kind kind;
    std::string code;     // camera_error, camera_stalled, camera_recovered, camera_playing
    std::string message;  // names the camera, the device and what to check
  };
  // Handlers run on the pipeline's threads (supervisor or streaming): post to your own.
  using EventHandler = std::function<void(const Event&)>;

  struct Counters {
    std::uint64_t captured = 0;  // frames through raw_tee
    std::uint64_t restarts = 0;
    bool stalled = false;
    bool playing = false;
    std::string last_error;
  };

  // Builds the pipeline (not yet playing). Throws std::runtime_error naming the camera and
  // what to fix when the configuration is invalid or an element is not installed. A
  // synthetic camera needs a feed (its renderer); other kinds ignore it.
  CameraPipeline(CameraConfig cfg, const core::Clock& clock,
                 std::unique_ptr<sim::camera::SyntheticFeed> feed = nullptr,
                 FrameWatchdog::Config watchdog = {});
  ~CameraPipeline();
  CameraPipeline(const CameraPipeline&) = delete;
  CameraPipeline& operator=(const CameraPipeline&) = delete;

  // Set the handler before start().
  void on_event(EventHandler h) { on_event_ = std::move(h); }
  // What perception found in a frame, for the burned-in overlay (any thread). It comes after
  // the frame has left the tee, so the overlay branch draws a frame's own detections when they
  // are there in time and otherwise the newest ones (at most half a second old).
  void set_detections(const image::FrameInfo& frame, std::vector<image::Detection> detections);
  // What the overlay draws into the frame of that PTS (see set_detections); empty for none.
  [[nodiscard]] std::vector<image::Detection> overlay_detections(std::uint64_t pts_ns);

  // Starts the supervisor, which plays the pipeline (and retries it); returns at once.
  void start();
  // Stops the pipeline (NULL state) and the threads; idempotent.
  void stop();

  [[nodiscard]] GstElement* pipeline() const { return pipeline_; }
  // video/x-raw,format=I420 at the camera's size and rate: request a src pad ("src_%u") and
  // link a queue to it to attach a branch.
  [[nodiscard]] GstElement* raw_tee() const { return raw_tee_; }
  // The camera's own H.264 (byte-stream, AU-aligned), or nullptr unless the source is H.264.
  [[nodiscard]] GstElement* h264_tee() const { return h264_tee_; }
  // The camera's own JPEGs (a USB camera in MJPEG mode), or nullptr.
  [[nodiscard]] GstElement* jpeg_tee() const { return jpeg_tee_; }
  // Where the H.264 branch attaches (the camera set hands it to CameraStream).
  [[nodiscard]] CameraTap tap() const {
    return {cfg_.id, pipeline_, raw_tee_, h264_tee_, cfg_.width, cfg_.height, cfg_.fps};
  }
  [[nodiscard]] const std::string& id() const { return cfg_.id; }
  [[nodiscard]] const CameraConfig& config() const { return cfg_; }
  [[nodiscard]] const image::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  [[nodiscard]] const PipelineDescription& description() const { return desc_; }
  [[nodiscard]] std::optional<image::FrameInfo> frame_for_pts(std::uint64_t pts_ns) const {
    return index_.find_info(pts_ns);
  }
  [[nodiscard]] std::optional<FrameIndex::Record> record_for_pts(std::uint64_t pts_ns) const {
    return index_.find(pts_ns);
  }
  // The seq of the newest frame through raw_tee (0 before the first).
  [[nodiscard]] std::uint64_t newest_seq() const { return seq_.load(); }
  // The newest frame's FrameSignature (hash 0 before the first): a frozen picture keeps it.
  [[nodiscard]] FrameSignature newest_signature() const {
    return {signature_.load(), texture_.load()};
  }
  [[nodiscard]] const core::Clock& clock() const { return clock_; }
  // A synthetic camera's ground truth by frame PTS (see frame_for_pts); nullptr for others.
  [[nodiscard]] std::shared_ptr<const sim::camera::GroundTruthLog> truth() const;
  [[nodiscard]] Counters counters() const;
  // A synthetic camera's renderer (the simulator's camera faults act on it); nullptr for others.
  [[nodiscard]] sim::camera::SyntheticFeed* synthetic_feed() const { return feed_.get(); }

 private:
  struct DynamicLink;  // a pad that appears at run time and where it goes
  static GstPadProbeReturn on_raw_buffer(GstPad* pad, GstPadProbeInfo* info, gpointer self);
  static void on_dynamic_pad(GstElement* element, GstPad* pad, gpointer link);
  void build();
  void supervise();
  bool play();
  void halt();
  void emit(Event::Kind kind, std::string code, std::string message);
  [[nodiscard]] std::string where() const;  // "camera 'front' (v4l2 /dev/video0)"
  [[nodiscard]] std::string hint() const;   // what to check for this kind
  std::int64_t capture_time_mono(GstBuffer* buf) const;
  void store_signature(const FrameSignature& s);

  CameraConfig cfg_;
  const core::Clock& clock_;
  image::CameraIntrinsics intrinsics_;
  PipelineDescription desc_;
  std::unique_ptr<sim::camera::SyntheticFeed> feed_;
  FrameWatchdog watchdog_;
  GstElement* pipeline_ = nullptr;
  GstElement* raw_tee_ = nullptr;
  GstElement* h264_tee_ = nullptr;
  GstElement* jpeg_tee_ = nullptr;
  std::vector<std::unique_ptr<DynamicLink>> dynamic_links_;
  FrameIndex index_;
  EventHandler on_event_;
  std::mutex newest_mu_;  // guards the newest detections, for frames whose own are late
  image::FrameInfo newest_frame_;
  std::vector<image::Detection> newest_;

  std::atomic<std::uint64_t> seq_{0};
  std::atomic<std::uint64_t> captured_{0};
  std::atomic<std::uint64_t> signature_{0};
  std::atomic<double> texture_{0};
  std::atomic<std::int64_t> last_frame_ns_{0};
  std::atomic<bool> running_{false};
  std::atomic<bool> playing_{false};
  FrameWatchdog::Config watchdog_cfg_;
  mutable std::mutex err_mu_;  // guards the three below (read by counters())
  std::string last_error_;
  std::uint64_t restarts_ = 0;
  bool stalled_ = false;
  std::string last_start_error_;  // supervisor thread only
  std::thread supervisor_;
};

}  // namespace scorpion::vehicle::media::capture
