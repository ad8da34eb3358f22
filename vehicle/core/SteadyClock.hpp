#pragma once

#include "vehicle/core/Clock.hpp"

namespace scorpion::vehicle::core {

// The real clock: std::chrono::steady_clock and system_clock.
class SteadyClock final : public Clock {
 public:
  [[nodiscard]] std::int64_t now_mono_ns() const override;
  [[nodiscard]] std::int64_t now_utc_us() const override;
  void sleep_until_mono_ns(std::int64_t t) const override;
};

}  // namespace scorpion::vehicle::core
