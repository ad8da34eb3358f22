#include "vehicle/sensors/LeakDebouncer.hpp"

namespace scorpion::vehicle::sensors {

bool LeakDebouncer::update(bool wet, std::int64_t t_ns) {
  if (!have_sample_ || wet != last_raw_) {
    have_sample_ = true;
    last_raw_ = wet;
    since_ns_ = t_ns;
  }
  const std::int64_t held = t_ns - since_ns_;
  if (wet && !leak_ && held >= wet_ns_) leak_ = true;
  if (!wet && leak_ && held >= dry_ns_) leak_ = false;
  return leak_;
}

}  // namespace scorpion::vehicle::sensors
