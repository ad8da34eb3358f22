#pragma once

#include <cstdint>
#include <string>

namespace scorpion::server::photosphere {

// Follows one yaw sweep through the control loop's snapshots, pure: which sweep is ours (the
// first whose id is past the one in force when it was asked for), how many frames came due
// since the last look (the rise of the loop's frames-due count: a slow look still owes each
// of them a picture, or the sweep ends a frame short) and how it ended. The snapshot's raw fields
// come in, so it is tested without a loop.
class SweepTracker {
 public:
  enum class State : std::uint8_t { kWaiting, kRunning, kDone, kAborted };

  // What one snapshot of the loop says about the sweeps (ControlSnapshot's sweep_* fields;
  // state as YawSweep::State: 0 idle, 1 running, 2 done, 3 aborted).
  struct Sample {
    std::uint32_t sweep_id = 0;
    std::uint8_t state = 0;
    int frames_due = 0;
    int frame_count = 0;
    double turned_rad = 0;
    double progress = 0;
    std::string reason;
  };

  // baseline_id: the loop's sweep id when the sweep was asked for.
  explicit SweepTracker(std::uint32_t baseline_id) : baseline_(baseline_id) {}

  // One look at the loop: how many frames came due since the last look (0 when none).
  int update(const Sample& s);

  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] bool finished() const {
    return state_ == State::kDone || state_ == State::kAborted;
  }
  [[nodiscard]] int frames_due() const { return due_; }
  [[nodiscard]] int frame_count() const { return count_; }
  [[nodiscard]] double turned_deg() const;
  [[nodiscard]] double progress() const { return progress_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::uint32_t baseline_;
  std::uint32_t id_ = 0;  // ours once seen
  State state_ = State::kWaiting;
  int due_ = 0;
  int handled_ = 0;  // frames due that a grab answered
  int count_ = 0;
  double turned_rad_ = 0;
  double progress_ = 0;
  std::string reason_;
};

}  // namespace scorpion::server::photosphere
