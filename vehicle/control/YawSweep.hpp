#pragma once

#include <cstdint>
#include <numbers>
#include <string_view>

namespace scorpion::vehicle::control {

struct YawSweepConfig {
  double rate_rad_s = std::numbers::pi / 36;  // 5 deg/s: slow enough that a frame is sharp
  double step_rad = std::numbers::pi / 18;    // a frame every 10 deg: 56 of the 66 deg overlap
};

// The photosphere's yaw-sweep manoeuvre, pure: while running it turns the held heading at a
// slow constant rate (station keeping holds the position meanwhile), counts the heading the
// vehicle has really turned (measured, unwrapped) and says when a frame is due: at the start
// and every step of measured turn (36 frames at 10 deg), done when the last is due; the last
// frame overlaps the first as much as any two neighbours, so the loop closes. The heading
// setpoint leads the vehicle by at most a step, so a vehicle that cannot turn (a thruster out,
// a strong current) makes the sweep wait instead of running away. Aborts say why.
class YawSweep {
 public:
  enum class State : std::uint8_t { kIdle, kRunning, kDone, kAborted };

  // Refuses (false) a rate outside 0.5-30 deg/s or a step outside 1-90 deg.
  bool start(const YawSweepConfig& config, double heading_rad);
  void abort(std::string_view reason);

  // One control cycle: the measured heading; returns the heading setpoint to hold. A frame is
  // due when frames_due() rose.
  double update(double heading_rad, double dt);

  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] bool running() const { return state_ == State::kRunning; }
  [[nodiscard]] double turned_rad() const { return turned_; }
  [[nodiscard]] double total_rad() const;
  [[nodiscard]] double progress() const;  // 0..1
  [[nodiscard]] int frames_due() const { return frames_; }
  // Frames a whole sweep takes (a full turn in steps).
  [[nodiscard]] int frame_count() const;
  // The turn rate the setpoint moves at this cycle (feed-forward for the yaw loop).
  [[nodiscard]] double setpoint_rate() const { return setpoint_rate_; }
  [[nodiscard]] std::string_view reason() const { return reason_; }
  [[nodiscard]] const YawSweepConfig& config() const { return config_; }

 private:
  YawSweepConfig config_{};
  State state_ = State::kIdle;
  double last_heading_ = 0;
  double turned_ = 0;    // measured, since the start
  double setpoint_ = 0;  // unwrapped, relative to the start heading
  double start_heading_ = 0;
  double setpoint_rate_ = 0;
  int frames_ = 0;
  std::string_view reason_;
};

std::string_view to_string(YawSweep::State s);

}  // namespace scorpion::vehicle::control
