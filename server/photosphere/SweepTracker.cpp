#include "server/photosphere/SweepTracker.hpp"

#include <numbers>

namespace scorpion::server::photosphere {

namespace {
constexpr std::uint8_t kRunning = 1, kDone = 2, kAborted = 3;
}

bool SweepTracker::update(const Sample& s) {
  if (finished()) return false;
  if (id_ == 0) {
    // A sweep id wraps only after four billion sweeps; any id other than the baseline is new.
    if (s.sweep_id == baseline_ || s.state == 0) return false;
    id_ = s.sweep_id;
    state_ = State::kRunning;
  }
  if (s.sweep_id != id_) {  // another sweep replaced ours: it ended unseen
    state_ = State::kAborted;
    if (reason_.empty()) reason_ = "replaced";
    return false;
  }
  due_ = s.frames_due;
  count_ = s.frame_count;
  turned_rad_ = s.turned_rad;
  progress_ = s.progress;
  const bool grab = due_ > handled_;
  if (grab) handled_ = due_;
  if (s.state == kDone) {
    state_ = State::kDone;
  } else if (s.state == kAborted) {
    state_ = State::kAborted;
    reason_ = s.reason;
  } else if (s.state != kRunning) {
    state_ = State::kAborted;
    reason_ = "stopped";
  }
  // The last frame is due in the cycle the sweep is done: it is still grabbed.
  return grab && state_ != State::kAborted;
}

double SweepTracker::turned_deg() const {
  return turned_rad_ * 180.0 / std::numbers::pi;
}

}  // namespace scorpion::server::photosphere
