#include "vehicle/safety/ThresholdLevel.hpp"

namespace scorpion::vehicle::safety {

ThresholdLevel::ThresholdLevel(bool higher_is_worse, double warn, double critical,
                               double hysteresis, std::int64_t hold_ns)
    : higher_is_worse_(higher_is_worse),
      warn_(warn),
      critical_(critical),
      hysteresis_(hysteresis),
      hold_ns_(hold_ns) {}

void ThresholdLevel::set(double warn, double critical, double hysteresis, std::int64_t hold_ns) {
  warn_ = warn;
  critical_ = critical;
  hysteresis_ = hysteresis;
  hold_ns_ = hold_ns;
}

bool ThresholdLevel::past(double value, double threshold) const {
  return higher_is_worse_ ? value >= threshold : value <= threshold;
}

Level ThresholdLevel::update(double value, std::int64_t now_ns) {
  // The level the reading is past, entering; and whether the present level still holds, with
  // the hysteresis in the reading's favour.
  const Level entering = past(value, critical_) ? Level::kCritical
                         : past(value, warn_)   ? Level::kWarning
                                                : Level::kNone;
  const double back = higher_is_worse_ ? -hysteresis_ : hysteresis_;
  Level holding = Level::kNone;
  if (past(value, critical_ + back)) {
    holding = Level::kCritical;
  } else if (past(value, warn_ + back)) {
    holding = Level::kWarning;
  }
  if (holding < level_) {
    level_ = holding;  // better: at once
  }
  if (entering > level_) {
    if (pending_ != entering) {
      pending_ = entering;
      pending_since_ns_ = now_ns;
    }
    if (now_ns - pending_since_ns_ >= hold_ns_) level_ = entering;
  } else {
    pending_ = Level::kNone;
  }
  return level_;
}

}  // namespace scorpion::vehicle::safety
