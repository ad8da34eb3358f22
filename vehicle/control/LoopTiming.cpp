#include "vehicle/control/LoopTiming.hpp"

#include <algorithm>

namespace scorpion::vehicle::control {

LoopTiming::LoopTiming(int window, std::int64_t nominal_ns)
    : window_(std::clamp(window, 1, kMaxWindow)), nominal_ns_(nominal_ns) {}

bool LoopTiming::add(std::int64_t period_ns) {
  samples_[static_cast<std::size_t>(n_++)] = period_ns;
  if (n_ < window_) return false;
  const auto begin = samples_.begin();
  const auto end = begin + n_;
  Summary s;
  s.samples = n_;
  // Nearest-rank percentiles; nth_element reorders in place, which the window no longer needs.
  const auto rank = [&](double q) {
    const int k = std::clamp(static_cast<int>(q * n_ + 0.999999) - 1, 0, n_ - 1);
    std::nth_element(begin, begin + k, end);
    return static_cast<double>(samples_[static_cast<std::size_t>(k)]) * 1e-3;
  };
  s.p50_us = rank(0.50);
  s.p99_us = rank(0.99);
  s.max_us = static_cast<double>(*std::max_element(begin, end)) * 1e-3;
  s.overruns = static_cast<int>(
      std::count_if(begin, end, [&](std::int64_t p) { return 2 * p > 3 * nominal_ns_; }));
  last_ = s;
  ++windows_;
  n_ = 0;
  return true;
}

}  // namespace scorpion::vehicle::control
