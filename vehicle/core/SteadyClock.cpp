#include "vehicle/core/SteadyClock.hpp"

#include <thread>

namespace scorpion::vehicle::core {

std::int64_t SteadyClock::now_mono_ns() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::int64_t SteadyClock::now_utc_us() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void SteadyClock::sleep_until_mono_ns(std::int64_t t) const {
  std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(t)));
}

}  // namespace scorpion::vehicle::core
