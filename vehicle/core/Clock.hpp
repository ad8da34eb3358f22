#pragma once

#include <chrono>
#include <cstdint>

namespace scorpion::vehicle::core {

// Every component that takes time takes it from a Clock, so tests can drive a
// 60 s dive in milliseconds of wall time.
class Clock {
 public:
  virtual ~Clock() = default;
  // Monotonic time in nanoseconds (steady; origin arbitrary but fixed).
  [[nodiscard]] virtual std::int64_t now_mono_ns() const = 0;
  // Wall-clock UTC in microseconds since the Unix epoch, reported beside t_mono_ns.
  [[nodiscard]] virtual std::int64_t now_utc_us() const = 0;
  // Blocks the calling thread until now_mono_ns() >= t. A manual clock returns at once.
  virtual void sleep_until_mono_ns(std::int64_t t) const = 0;

  [[nodiscard]] double now_s() const { return static_cast<double>(now_mono_ns()) * 1e-9; }
};

}  // namespace scorpion::vehicle::core
