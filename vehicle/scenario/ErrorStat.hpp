#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace scorpion::vehicle::scenario {

// Maximum absolute value and RMS of an error signal over the evaluation window.
class ErrorStat {
 public:
  void add(double e) {
    max_ = std::max(max_, std::abs(e));
    sum_sq_ += e * e;
    ++n_;
  }
  [[nodiscard]] double max() const { return max_; }
  [[nodiscard]] double rms() const {
    return n_ > 0 ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0;
  }
  [[nodiscard]] std::int64_t count() const { return n_; }

 private:
  double max_ = 0;
  double sum_sq_ = 0;
  std::int64_t n_ = 0;
};

}  // namespace scorpion::vehicle::scenario
