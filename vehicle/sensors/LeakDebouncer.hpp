#pragma once

#include <cstdint>

namespace scorpion::vehicle::sensors {

// A leak probe's contacts bounce and a splash can touch them for a moment: the leak is reported
// once the probe has read wet for `wet_ns` without a break, and cleared only after `dry_ns` dry.
class LeakDebouncer {
 public:
  LeakDebouncer(std::int64_t wet_ns, std::int64_t dry_ns) : wet_ns_(wet_ns), dry_ns_(dry_ns) {}

  // Feeds one sample at time t (monotonic ns); returns the debounced state.
  bool update(bool wet, std::int64_t t_ns);
  [[nodiscard]] bool leak() const { return leak_; }

 private:
  std::int64_t wet_ns_;
  std::int64_t dry_ns_;
  bool leak_ = false;
  bool last_raw_ = false;
  bool have_sample_ = false;
  std::int64_t since_ns_ = 0;  // when the raw reading last changed
};

}  // namespace scorpion::vehicle::sensors
