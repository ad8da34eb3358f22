#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>

namespace scorpion::server::photosphere {

// The vehicle's recent attitudes by time, pure: a frame reaches the server a few camera
// periods after it was captured, and at a sweep's 5-20 deg/s that is degrees of turn, so a
// frame gets the attitude of its own capture time, interpolated (slerp) between the two
// samples around it. Keeps the last couple of seconds.
class AttitudeHistory {
 public:
  struct Sample {
    std::int64_t t_mono_ns = 0;
    std::array<double, 4> attitude_wxyz{1, 0, 0, 0};
    std::array<double, 3> position_ned{};
  };

  explicit AttitudeHistory(std::int64_t keep_ns = 2'000'000'000) : keep_ns_(keep_ns) {}

  // Samples in time order; an older or repeated time is ignored.
  void add(const Sample& s);
  // The pose at t: interpolated between the samples around it; nothing before the oldest
  // sample or after the newest (a frame from the future is not guessed at).
  [[nodiscard]] std::optional<Sample> at(std::int64_t t_mono_ns) const;
  [[nodiscard]] std::int64_t newest_ns() const {
    return samples_.empty() ? 0 : samples_.back().t_mono_ns;
  }
  void clear() { samples_.clear(); }

 private:
  std::int64_t keep_ns_;
  std::deque<Sample> samples_;
};

}  // namespace scorpion::server::photosphere
