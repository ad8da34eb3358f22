#include "vehicle/manipulator/Manipulator.hpp"

#include <cmath>

namespace scorpion::vehicle::manipulator {

Manipulator::Manipulator(std::string name, std::vector<AxisSpec> axes, std::int64_t dead_man_ns)
    : name_(std::move(name)), dead_man_ns_(dead_man_ns) {
  for (auto& a : axes) {
    status_.push_back({a.name});
    axes_.emplace_back(std::move(a));
  }
  unwrap_.resize(axes_.size());
  cmds_.assign(axes_.size(), 0.0);
}

bool Manipulator::command(const std::vector<double>& cmds, std::int64_t t_ns) {
  if (cmds.size() != axes_.size()) return false;
  for (double c : cmds) {
    if (!std::isfinite(c) || c < -1 || c > 1) return false;
  }
  cmds_ = cmds;
  last_cmd_ns_ = t_ns;
  have_cmd_ = true;
  return true;
}

bool Manipulator::input_stale(std::int64_t t_ns) const {
  return !have_cmd_ || t_ns - last_cmd_ns_ > dead_man_ns_;
}

std::vector<double> Manipulator::step(std::int64_t t_ns, double dt_s,
                                      const std::vector<AxisFeedback>& fb) {
  std::vector<double> duties(axes_.size(), 0.0);
  const bool stale = input_stale(t_ns);
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    AxisFeedback f = i < fb.size() ? fb[i] : AxisFeedback{};
    auto& st = status_[i];
    if (axes_[i].spec().kind == AxisKind::kContinuous) {
      f.position = unwrap_[i].update(f.position);
      st.turns = unwrap_[i].turns();
    }
    if (stale) axes_[i].stop();
    // A stale operator commands nothing; a held grip still gets its hold duty.
    duties[i] = axes_[i].step(stale ? 0.0 : cmds_[i], dt_s, f);
    st.state = axes_[i].state();
    st.position = f.position;
    st.current_a = f.current_a;
    st.duty = duties[i];
  }
  return duties;
}

void Manipulator::stop_all() {
  for (auto& a : axes_) a.stop();
  cmds_.assign(axes_.size(), 0.0);
  have_cmd_ = false;
}

}  // namespace scorpion::vehicle::manipulator
