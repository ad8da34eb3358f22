#include "vehicle/media/capture/FrameRing.hpp"

#include <algorithm>

namespace scorpion::vehicle::media::capture {

FrameRing::FrameRing(Limits limits) : limits_(limits) {
  limits_.max_frames = std::max<std::size_t>(1, limits_.max_frames);
}

void FrameRing::push(const cv::Mat& i420, const image::FrameInfo& info) {
  const std::lock_guard lock(mu_);
  if (!frames_.empty() && info.seq <= frames_.back().info.seq) {
    frames_.clear();
    bytes_ = 0;
    pinned_.clear();  // their seqs will name new pictures
  }
  frames_.push_back({i420, info});
  bytes_ += bytes_of(i420);
  evict_locked();
}

void FrameRing::evict_locked() {
  const std::int64_t newest_t = frames_.back().info.t_capture_mono_ns;
  while (frames_.size() > 1) {
    const Frame& old = frames_.front();
    const bool too_many = frames_.size() > limits_.max_frames;
    const bool too_old = newest_t - old.info.t_capture_mono_ns > limits_.max_age_ns;
    const bool too_big = bytes_ > limits_.max_bytes;
    if (!too_many && !too_old && !too_big) break;
    bytes_ -= bytes_of(old.i420);
    frames_.pop_front();
  }
}

FrameRing::Lookup FrameRing::find(std::uint64_t seq, Frame& out) {
  const std::lock_guard lock(mu_);
  const auto pinned = std::find_if(pinned_.begin(), pinned_.end(),
                                   [seq](const Frame& f) { return f.info.seq == seq; });
  if (pinned != pinned_.end()) {
    out = *pinned;
    std::rotate(pinned, pinned + 1, pinned_.end());  // just used: the last to go
    return Lookup::kFound;
  }
  if (frames_.empty()) return Lookup::kEmpty;
  if (seq > frames_.back().info.seq) return Lookup::kNotYet;
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), seq,
                                   [](const Frame& f, std::uint64_t s) { return f.info.seq < s; });
  if (it == frames_.end() || it->info.seq != seq) return Lookup::kGone;
  out = *it;
  return Lookup::kFound;
}

bool FrameRing::pin(std::uint64_t seq) {
  const std::lock_guard lock(mu_);
  auto pinned = std::find_if(pinned_.begin(), pinned_.end(),
                             [seq](const Frame& f) { return f.info.seq == seq; });
  if (pinned != pinned_.end()) {
    std::rotate(pinned, pinned + 1, pinned_.end());
    return true;
  }
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), seq,
                                   [](const Frame& f, std::uint64_t s) { return f.info.seq < s; });
  if (it == frames_.end() || it->info.seq != seq) return false;
  pinned_.push_back(*it);  // shares the pixels with the ring while both hold it
  while (pinned_.size() > std::max<std::size_t>(1, limits_.max_pinned)) pinned_.pop_front();
  return true;
}

bool FrameRing::newest(Frame& out) const {
  const std::lock_guard lock(mu_);
  if (frames_.empty()) return false;
  out = frames_.back();
  return true;
}

FrameRing::Span FrameRing::span() const {
  const std::lock_guard lock(mu_);
  if (frames_.empty()) return {};
  return {frames_.front().info.seq, frames_.back().info.seq, frames_.size(), bytes_,
          pinned_.size()};
}

void FrameRing::clear() {
  const std::lock_guard lock(mu_);
  frames_.clear();
  bytes_ = 0;
  pinned_.clear();
}

}  // namespace scorpion::vehicle::media::capture
