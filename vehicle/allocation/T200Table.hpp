#pragma once

#include <string>
#include <vector>

namespace scorpion::vehicle::allocation {

// The Blue Robotics T200 measured performance (public data, Sept 2019) at one supply
// voltage: thrust and current against PWM. Thrust in N (kgf x 9.80665), signed.
class T200Table {
 public:
  struct Row {
    double pwm_us;
    double thrust_n;
    double current_a;
  };

  // The embedded tables (10, 12, ..., 20 V), linearly interpolated in voltage.
  // Throws std::invalid_argument naming the voltage when it is outside 10-20 V.
  static T200Table at_voltage(double volts);
  // Reads one table in Blue Robotics' CSV format (PWM us, RPM, A, V, W, kgf, ...).
  static T200Table from_csv(const std::string& path);

  [[nodiscard]] double voltage() const { return voltage_; }
  [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }

  // The measured curve, interpolated (not inverted: may be non-monotone at the ends).
  [[nodiscard]] double thrust_at_pwm(double pwm_us) const;
  [[nodiscard]] double current_at_pwm(double pwm_us) const;
  // Limits as positive numbers: the strongest forward and reverse thrust.
  [[nodiscard]] double max_forward_n() const;
  [[nodiscard]] double max_reverse_n() const;
  // The inverse of a monotone fit of the curve; 1500 us (neutral) inside the dead band.
  [[nodiscard]] double pwm_for_thrust(double thrust_n) const;
  // Current drawn while delivering thrust_n (from the table, through pwm_for_thrust).
  [[nodiscard]] double current_for_thrust(double thrust_n) const;

 private:
  double voltage_ = 0;
  std::vector<Row> rows_;
  // rows_ with the thrust replaced by a monotone fit (the strongest thrust reached at or
  // nearer neutral), built once so that pwm_for_thrust is a binary search.
  std::vector<Row> fit_;

  // Validates the rows (naming source in the message) and builds fit_.
  static T200Table from_rows(double volts, std::vector<Row> rows, const std::string& source);
};

}  // namespace scorpion::vehicle::allocation
