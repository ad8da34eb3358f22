#pragma once

#include <cstdint>

namespace scorpion::vehicle::safety {

// How bad a reading is: 0 fine, 1 warning, 2 critical.
enum class Level { kNone = 0, kWarning = 1, kCritical = 2 };

// A reading judged against a warning and a critical threshold, with a hysteresis band and a
// hold time: a level is entered once the reading has stayed past its threshold for hold_ns,
// and left once it is back inside by the hysteresis (at once). Pure, times passed in.
class ThresholdLevel {
 public:
  // higher_is_worse: temperature, current; false: voltage.
  ThresholdLevel(bool higher_is_worse, double warn, double critical, double hysteresis,
                 std::int64_t hold_ns);
  void set(double warn, double critical, double hysteresis, std::int64_t hold_ns);

  Level update(double value, std::int64_t now_ns);
  [[nodiscard]] Level level() const { return level_; }

 private:
  [[nodiscard]] bool past(double value, double threshold) const;

  bool higher_is_worse_;
  double warn_;
  double critical_;
  double hysteresis_;
  std::int64_t hold_ns_;
  Level level_ = Level::kNone;
  Level pending_ = Level::kNone;  // the level the reading is past now, waiting out the hold
  std::int64_t pending_since_ns_ = 0;
};

}  // namespace scorpion::vehicle::safety
