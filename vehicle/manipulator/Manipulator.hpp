#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vehicle/manipulator/AxisController.hpp"
#include "vehicle/manipulator/ContinuousAngle.hpp"

namespace scorpion::vehicle::manipulator {

struct AxisStatus {
  std::string name;
  AxisState state = AxisState::kIdle;
  double position = 0;  // unbounded for a continuous axis
  int turns = 0;        // continuous axis only
  double current_a = 0;
  double duty = 0;
};

// One arm (Stinger) or gripper (Pincer): its axes' controllers and a dead-man, so that an
// operator whose input goes stale stops the arm; a held grip is kept, since dropping what the
// arm holds is never the safe choice.
class Manipulator {
 public:
  Manipulator(std::string name, std::vector<AxisSpec> axes, std::int64_t dead_man_ns);

  // The operator's velocity commands, one per axis in [-1, 1]; false (and nothing changes)
  // when the count is wrong or a value is not finite.
  bool command(const std::vector<double>& cmds, std::int64_t t_ns);
  // One control step: feedback per axis (position wrapped in (-pi, pi] for a continuous axis)
  // in, motor duties out.
  std::vector<double> step(std::int64_t t_ns, double dt_s, const std::vector<AxisFeedback>& fb);
  // Every axis stopped now (disarm, failsafe); held grips stay held.
  void stop_all();

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::size_t axis_count() const { return axes_.size(); }
  [[nodiscard]] const std::vector<AxisStatus>& status() const { return status_; }
  [[nodiscard]] bool input_stale(std::int64_t t_ns) const;
  [[nodiscard]] const AxisSpec& spec(std::size_t i) const { return axes_[i].spec(); }

 private:
  std::string name_;
  std::vector<AxisController> axes_;
  std::vector<ContinuousAngle> unwrap_;
  std::vector<double> cmds_;
  std::vector<AxisStatus> status_;
  std::int64_t dead_man_ns_;
  std::int64_t last_cmd_ns_ = 0;
  bool have_cmd_ = false;
};

}  // namespace scorpion::vehicle::manipulator
