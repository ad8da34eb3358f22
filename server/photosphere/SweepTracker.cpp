#include "server/photosphere/SweepTracker.hpp"

#include <algorithm>
#include <numbers>

namespace scorpion::server::photosphere {

namespace {
constexpr std::uint8_t kRunning = 1, kDone = 2, kAborted = 3;
}

int SweepTracker::update(const Sample& s) {
  if (finished()) return 0;
  if (id_ == 0) {
    // A sweep id wraps only after four billion sweeps; any id other than the baseline is new.
    if (s.sweep_id == baseline_ || s.state == 0) return 0;
    id_ = s.sweep_id;
    state_ = State::kRunning;
  }
  if (s.sweep_id != id_) {  // another sweep replaced ours: it ended unseen
    state_ = State::kAborted;
    if (reason_.empty()) reason_ = "replaced";
    return 0;
  }
  due_ = s.frames_due;
  count_ = s.frame_count;
  turned_rad_ = s.turned_rad;
  progress_ = s.progress;
  const int newly = due_ > handled_ ? due_ - handled_ : 0;
  handled_ = std::max(handled_, due_);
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
  return state_ == State::kAborted ? 0 : newly;
}

double SweepTracker::turned_deg() const {
  return turned_rad_ * 180.0 / std::numbers::pi;
}

}  // namespace scorpion::server::photosphere
