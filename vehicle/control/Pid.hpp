#pragma once

namespace scorpion::vehicle::control {

struct PidGains {
  double kp = 0;
  double ki = 0;
  double kd = 0;
  double integral_limit = 0;  // |ki * integral| never exceeds this (in output units)
  double output_limit = 0;    // 0 = unlimited
  double back_calc = 0;  // anti-windup gain (1/s): bleeds the integrator by what was not achieved
};

// PID with derivative on measurement (no kick on setpoint steps) and back-calculation
// anti-windup from the output the actuators really achieved.
class Pid {
 public:
  explicit Pid(const PidGains& g = {}) : g_(g) {}

  // error = setpoint - measurement; measured_rate is d(measurement)/dt from a sensor.
  double update(double error, double measured_rate, double dt, double feed_forward = 0);
  // Called after allocation with the part of the last output the thrusters delivered.
  void back_calculate(double achieved_output, double dt);
  void reset(double integral_output = 0) { integral_ = integral_output; }
  [[nodiscard]] double integral_output() const { return integral_; }
  [[nodiscard]] double last_output() const { return last_output_; }
  void set_gains(const PidGains& g) { g_ = g; }
  [[nodiscard]] const PidGains& gains() const { return g_; }

 private:
  PidGains g_;
  double integral_ = 0;  // kept in output units so gain changes are bumpless
  double last_output_ = 0;
};

}  // namespace scorpion::vehicle::control
