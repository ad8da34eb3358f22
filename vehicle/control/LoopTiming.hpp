#pragma once

#include <array>
#include <cstdint>

namespace scorpion::vehicle::control {

// The control loop's period, measured on its own thread, summarised per window (the last
// second, about): median, 99th percentile and worst period, and how many periods overran 1.5x
// the nominal one. Fixed storage, no heap: it runs inside the loop.
class LoopTiming {
 public:
  static constexpr int kMaxWindow = 512;
  struct Summary {
    int samples = 0;
    double p50_us = 0;
    double p99_us = 0;
    double max_us = 0;
    int overruns = 0;  // periods longer than 1.5x nominal in the window
  };

  // window: periods per summary (clamped to kMaxWindow); nominal_ns: the configured period.
  LoopTiming(int window, std::int64_t nominal_ns);

  // One measured period; true when it completed a window (then last() is new).
  bool add(std::int64_t period_ns);
  [[nodiscard]] const Summary& last() const { return last_; }
  [[nodiscard]] std::uint64_t windows() const { return windows_; }

 private:
  int window_;
  std::int64_t nominal_ns_;
  std::array<std::int64_t, kMaxWindow> samples_{};
  int n_ = 0;
  Summary last_{};
  std::uint64_t windows_ = 0;
};

}  // namespace scorpion::vehicle::control
