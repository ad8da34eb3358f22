// The ring of recent raw frames: found by seq while kept, gone once evicted by count, age or
// bytes, not yet for a seq beyond the newest, emptied when the camera restarts; a reader's
// frame outlives its eviction.
#include <gtest/gtest.h>

#include "vehicle/media/capture/FrameRing.hpp"

using scorpion::vehicle::image::FrameInfo;
using scorpion::vehicle::media::capture::FrameRing;
using Lookup = FrameRing::Lookup;

namespace {
constexpr std::int64_t kFrameNs = 66'666'666;  // 15 fps (45 intervals just inside 3 s)

// A 640x360 I420 frame whose first pixel is its seq (to tell the frames apart).
cv::Mat frame_pixels(std::uint64_t seq, int w = 640, int h = 360) {
  cv::Mat m(h * 3 / 2, w, CV_8UC1, cv::Scalar(0));
  m.at<std::uint8_t>(0, 0) = static_cast<std::uint8_t>(seq);
  return m;
}

FrameInfo info(std::uint64_t seq) {
  FrameInfo fi;
  fi.seq = seq;
  fi.t_capture_mono_ns = static_cast<std::int64_t>(seq) * kFrameNs;
  fi.t_capture_utc_us = 1'700'000'000'000'000 + fi.t_capture_mono_ns / 1000;
  return fi;
}

void push_range(FrameRing& ring, std::uint64_t from, std::uint64_t to) {
  for (auto s = from; s <= to; ++s) ring.push(frame_pixels(s), info(s));
}
}  // namespace

TEST(FrameRing, FindsEveryKeptFrameBySeq) {
  FrameRing ring;
  FrameRing::Frame f;
  EXPECT_EQ(ring.find(1, f), Lookup::kEmpty);
  EXPECT_FALSE(ring.newest(f));
  push_range(ring, 1, 10);
  for (std::uint64_t s = 1; s <= 10; ++s) {
    ASSERT_EQ(ring.find(s, f), Lookup::kFound) << s;
    EXPECT_EQ(f.info.seq, s);
    EXPECT_EQ(f.i420.at<std::uint8_t>(0, 0), s);
    EXPECT_EQ(f.info.t_capture_utc_us, info(s).t_capture_utc_us);
  }
  EXPECT_EQ(ring.find(11, f), Lookup::kNotYet);
  ASSERT_TRUE(ring.newest(f));
  EXPECT_EQ(f.info.seq, 10U);
  const auto span = ring.span();
  EXPECT_EQ(span.oldest_seq, 1U);
  EXPECT_EQ(span.newest_seq, 10U);
  EXPECT_EQ(span.frames, 10U);
  EXPECT_EQ(span.bytes, 10U * 640U * 540U);
}

TEST(FrameRing, KeepsThreeSecondsByCaptureTime) {
  FrameRing ring;            // defaults: 3 s, 120 frames, 48 MiB
  push_range(ring, 1, 300);  // 20 s at 15 fps
  const auto span = ring.span();
  EXPECT_EQ(span.newest_seq, 300U);
  // 3 s at 15 fps: the newest and the 45 before it.
  EXPECT_EQ(span.oldest_seq, 255U);
  EXPECT_EQ(span.frames, 46U);
  FrameRing::Frame f;
  EXPECT_EQ(ring.find(254, f), Lookup::kGone);
  EXPECT_EQ(ring.find(1, f), Lookup::kGone);
  EXPECT_EQ(ring.find(255, f), Lookup::kFound);
}

TEST(FrameRing, BoundedByFramesAndBytes) {
  FrameRing by_count(FrameRing::Limits{5, 3'000'000'000, 1U << 30});
  push_range(by_count, 1, 20);
  EXPECT_EQ(by_count.span().oldest_seq, 16U);
  EXPECT_EQ(by_count.span().frames, 5U);

  // 1080p frames are 3.1 MB: 10 MB hold three of them.
  FrameRing by_bytes(FrameRing::Limits{120, 3'000'000'000, 10U * 1000U * 1000U});
  for (std::uint64_t s = 1; s <= 8; ++s) by_bytes.push(frame_pixels(s, 1920, 1080), info(s));
  EXPECT_EQ(by_bytes.span().frames, 3U);
  EXPECT_LE(by_bytes.span().bytes, 10U * 1000U * 1000U);
  EXPECT_EQ(by_bytes.span().newest_seq, 8U);

  // A frame larger than the whole budget is still kept, alone: the newest always is.
  FrameRing tiny(FrameRing::Limits{120, 3'000'000'000, 1000});
  push_range(tiny, 1, 3);
  EXPECT_EQ(tiny.span().frames, 1U);
  EXPECT_EQ(tiny.span().newest_seq, 3U);
}

TEST(FrameRing, DroppedFramesAreGoneNotFound) {
  FrameRing ring;
  for (const std::uint64_t s : {1, 2, 4, 7}) ring.push(frame_pixels(s), info(s));
  FrameRing::Frame f;
  EXPECT_EQ(ring.find(3, f), Lookup::kGone);
  EXPECT_EQ(ring.find(5, f), Lookup::kGone);
  EXPECT_EQ(ring.find(4, f), Lookup::kFound);
  EXPECT_EQ(ring.span().frames, 4U);
}

TEST(FrameRing, ARestartedCameraEmptiesTheRing) {
  FrameRing ring;
  push_range(ring, 1, 40);
  // The pipeline restarted: seq counts from 1 again, with a later capture time.
  FrameInfo again = info(1);
  again.t_capture_mono_ns = info(40).t_capture_mono_ns + 2'000'000'000;
  ring.push(frame_pixels(201), again);
  FrameRing::Frame f;
  EXPECT_EQ(ring.span().frames, 1U);
  ASSERT_EQ(ring.find(1, f), Lookup::kFound);
  EXPECT_EQ(f.i420.at<std::uint8_t>(0, 0), 201);  // the new picture, never the old seq 1
  EXPECT_EQ(ring.find(30, f), Lookup::kNotYet);
}

TEST(FrameRing, AReadersFrameOutlivesItsEviction) {
  FrameRing ring(FrameRing::Limits{2, 3'000'000'000, 1U << 30});
  push_range(ring, 1, 2);
  FrameRing::Frame held;
  ASSERT_EQ(ring.find(1, held), Lookup::kFound);
  push_range(ring, 3, 10);
  EXPECT_EQ(ring.find(1, held), Lookup::kGone);
  EXPECT_EQ(held.info.seq, 1U);
  EXPECT_EQ(held.i420.at<std::uint8_t>(0, 0), 1);
  EXPECT_EQ(held.i420.rows, 540);
  ring.clear();
  EXPECT_EQ(ring.span().frames, 0U);
}

TEST(FrameRing, AFrozenFrameIsPinnedBeyondTheRing) {
  FrameRing ring(FrameRing::Limits{120, 3'000'000'000, 1U << 30, 2});
  push_range(ring, 1, 10);
  EXPECT_FALSE(ring.pin(11));  // not captured yet
  ASSERT_TRUE(ring.pin(4));
  ASSERT_TRUE(ring.pin(4));  // again: still one pinned frame
  EXPECT_EQ(ring.span().pinned, 1U);
  push_range(ring, 11, 300);  // 20 s on: 4 has long left the ring
  FrameRing::Frame f;
  ASSERT_EQ(ring.find(4, f), Lookup::kFound);
  EXPECT_EQ(f.i420.at<std::uint8_t>(0, 0), 4);
  EXPECT_EQ(ring.find(5, f), Lookup::kGone);
  EXPECT_FALSE(ring.pin(5));  // gone: cannot be pinned any more
  // Two pinned at most: the least recently used goes.
  ASSERT_TRUE(ring.pin(290));
  ASSERT_EQ(ring.find(4, f), Lookup::kFound);  // 4 used: 290 is now the older
  ASSERT_TRUE(ring.pin(295));
  EXPECT_EQ(ring.span().pinned, 2U);
  push_range(ring, 301, 400);
  EXPECT_EQ(ring.find(4, f), Lookup::kFound);
  EXPECT_EQ(ring.find(295, f), Lookup::kFound);
  EXPECT_EQ(ring.find(290, f), Lookup::kGone);
  // A camera restart forgets them: seq 4 will name a new picture.
  FrameInfo again = info(1);
  again.t_capture_mono_ns = info(400).t_capture_mono_ns + 1;
  ring.push(frame_pixels(77), again);
  EXPECT_EQ(ring.span().pinned, 0U);
  EXPECT_EQ(ring.find(4, f), Lookup::kNotYet);
}
