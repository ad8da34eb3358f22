#pragma once

namespace scorpion::vehicle::manipulator {

// An unbounded angle from a sensor that wraps at +-pi (the wrist's absolute encoder): each
// reading is unwrapped against the last, so the wrist's turns are counted, never lost.
class ContinuousAngle {
 public:
  // Feeds one wrapped reading in (-pi, pi]; returns the unbounded angle.
  double update(double wrapped_rad);
  [[nodiscard]] double angle() const { return angle_; }
  // Whole turns from the start, toward zero (-1.5 turns is -1).
  [[nodiscard]] int turns() const;

 private:
  double angle_ = 0;
  double last_ = 0;
  bool have_ = false;
};

}  // namespace scorpion::vehicle::manipulator
