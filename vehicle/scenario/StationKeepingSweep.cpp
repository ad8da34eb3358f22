#include "vehicle/scenario/StationKeepingSweep.hpp"

#include <cmath>
#include <numbers>

#include "vehicle/scenario/ScenarioRunner.hpp"

namespace scorpion::vehicle::scenario {

Scenario StationKeepingSweep::variant(double direction_deg, std::uint64_t seed) const {
  Scenario s = base_;
  const double speed = std::hypot(base_.current_ned[0], base_.current_ned[1]);
  const double a = direction_deg * std::numbers::pi / 180;
  s.current_ned = {speed * std::cos(a), speed * std::sin(a), base_.current_ned[2]};
  s.seed = seed;
  s.name = base_.name + " [current to " + std::to_string(static_cast<int>(direction_deg)) +
           " deg, seed " + std::to_string(seed) + "]";
  return s;
}

void StationKeepingSweep::fold(Worst& w, const ScenarioReport& r, const std::string& run_name) {
  ++w.runs;
  w.control_max_m = std::max(w.control_max_m, r.control_horizontal_m.max());
  w.control_rms_m = std::max(w.control_rms_m, r.control_horizontal_m.rms());
  if (r.truth_horizontal_m.max() >= w.truth_max_m) {
    w.truth_max_m = r.truth_horizontal_m.max();
    w.worst_truth_run = run_name;
  }
  w.truth_rms_m = std::max(w.truth_rms_m, r.truth_horizontal_m.rms());
  w.depth_max_m = std::max(w.depth_max_m, r.depth_m.max());
  w.yaw_max_deg = std::max(w.yaw_max_deg, r.yaw_deg.max());
  w.held_fraction_min = std::min(w.held_fraction_min, r.held_fraction);
  w.time_saturated_max_s = std::max(w.time_saturated_max_s, r.time_saturated_s);
  w.energy_max_j = std::max(w.energy_max_j, r.energy_j);
}

StationKeepingSweep::Worst StationKeepingSweep::run(const std::vector<double>& directions_deg,
                                                    int seeds) const {
  Worst w;
  for (double d : directions_deg) {
    for (int s = 1; s <= seeds; ++s) {
      const ScenarioRunner runner(variant(d, static_cast<std::uint64_t>(s)));
      fold(w, runner.run(),
           "direction " + std::to_string(static_cast<int>(d)) + " deg, seed " + std::to_string(s));
    }
  }
  return w;
}

}  // namespace scorpion::vehicle::scenario
