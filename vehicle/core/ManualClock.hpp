#pragma once

#include <atomic>

#include "vehicle/core/Clock.hpp"

namespace scorpion::vehicle::core {

// A clock that moves only when told to: tests and the offline simulator use it.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(std::int64_t start_mono_ns = 0,
                       std::int64_t utc_at_start_us = 1'700'000'000'000'000)
      : mono_ns_(start_mono_ns), utc_offset_us_(utc_at_start_us - start_mono_ns / 1000) {}

  [[nodiscard]] std::int64_t now_mono_ns() const override { return mono_ns_.load(); }
  [[nodiscard]] std::int64_t now_utc_us() const override {
    return mono_ns_.load() / 1000 + utc_offset_us_;
  }
  // A manual clock never waits: sleeping to t means jumping to t.
  void sleep_until_mono_ns(std::int64_t t) const override {
    std::int64_t cur = mono_ns_.load();
    while (cur < t && !mono_ns_.compare_exchange_weak(cur, t)) {
    }
  }

  void advance_ns(std::int64_t dt) { mono_ns_.fetch_add(dt); }
  void advance_s(double dt) { advance_ns(static_cast<std::int64_t>(dt * 1e9)); }
  void set_mono_ns(std::int64_t t) { mono_ns_.store(t); }

 private:
  mutable std::atomic<std::int64_t> mono_ns_;
  std::int64_t utc_offset_us_;
};

}  // namespace scorpion::vehicle::core
