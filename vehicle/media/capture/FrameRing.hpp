#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>

#include <opencv2/core/mat.hpp>

#include "vehicle/image/FrameInfo.hpp"

namespace scorpion::vehicle::media::capture {

// The last few seconds of a camera's raw frames, by seq, so that a user who froze the picture
// measures on the very frame that was shown and not on the newest one (the vehicle moves in
// between). Bounded three ways: a number of frames, an age (capture time behind the newest
// frame) and a number of bytes, whichever binds first; the newest frame is always kept. Frames
// are shared read-only: a reader's copy of a Mat keeps its pixels alive after eviction. Any
// thread; pure (no GStreamer), so it is tested alone. A frozen picture must outlast the ring
// (an operator clicks for tens of seconds): pin() keeps a kept frame beyond the ring, among the
// few most recently pinned or used ones (max_pinned), until a camera restart.
class FrameRing {
 public:
  struct Limits {
    std::size_t max_frames = 120;
    std::int64_t max_age_ns = 3'000'000'000;      // 3 s behind the newest frame
    std::size_t max_bytes = 48U * 1024U * 1024U;  // per camera
    std::size_t max_pinned = 8;                   // frozen frames kept beyond the ring
  };
  struct Frame {
    cv::Mat i420;  // CV_8UC1, height * 3 / 2 rows (Y, U, V packed); never written to
    image::FrameInfo info;
  };
  // What a lookup by seq found: the frame, one already evicted (or dropped before it reached
  // the ring), one newer than any kept (not captured yet, or from before a camera restart), or
  // an empty ring.
  enum class Lookup { kFound, kGone, kNotYet, kEmpty };
  // The seqs kept, oldest to newest (count may be below newest - oldest + 1 when frames were
  // dropped upstream); all zero when empty.
  struct Span {
    std::uint64_t oldest_seq = 0;
    std::uint64_t newest_seq = 0;
    std::size_t frames = 0;
    std::size_t bytes = 0;
    std::size_t pinned = 0;
  };

  FrameRing() : FrameRing(Limits{}) {}
  explicit FrameRing(Limits limits);

  // Adds a frame (the Mat is shared, not copied: the caller must not write into it again). A
  // seq not above the newest kept means the camera restarted (seq counts from 1 again): the
  // ring is emptied first, so an old seq can never name a new picture.
  void push(const cv::Mat& i420, const image::FrameInfo& info);
  // The frame of that seq, in the ring or pinned (a pinned one then counts as just used).
  Lookup find(std::uint64_t seq, Frame& out);
  // Keeps the frame of that seq (in the ring or pinned already) beyond the ring; the least
  // recently used pinned frame goes when there are more than max_pinned. False when it is
  // neither in the ring nor pinned.
  bool pin(std::uint64_t seq);
  // False when empty.
  bool newest(Frame& out) const;
  [[nodiscard]] Span span() const;
  void clear();
  [[nodiscard]] const Limits& limits() const { return limits_; }

 private:
  static std::size_t bytes_of(const cv::Mat& m) { return m.total() * m.elemSize(); }
  void evict_locked();

  Limits limits_;
  mutable std::mutex mu_;
  std::deque<Frame> frames_;  // ascending seq
  std::size_t bytes_ = 0;
  std::deque<Frame> pinned_;  // most recently pinned or used last
};

}  // namespace scorpion::vehicle::media::capture
