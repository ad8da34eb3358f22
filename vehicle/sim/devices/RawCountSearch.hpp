#pragma once

#include <cstdint>

namespace scorpion::vehicle::sim::devices {

// The 24-bit raw count whose compensated value is closest to `target`, for a compensation that
// is monotone over the counts (rising or falling: a BMP388's pressure falls as its count rises).
// The emulators use it to turn the simulator's truth into what the chip would send.
template <typename F>
std::uint32_t raw_count_for(F value, double target) {
  std::uint32_t lo = 0, hi = (1U << 24U) - 1U;
  const bool rising = value(hi) >= value(lo);
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    const bool below = rising ? value(mid) < target : value(mid) > target;
    if (below)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace scorpion::vehicle::sim::devices
