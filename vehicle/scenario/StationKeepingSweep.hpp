#pragma once

#include <string>
#include <vector>

#include "vehicle/scenario/Scenario.hpp"
#include "vehicle/scenario/ScenarioReport.hpp"

namespace scorpion::vehicle::scenario {

// The station-keeping sweep: one base scenario (a shipped JSON file) run with its
// steady current turned to each of 8 compass directions (same speed) and with seeds 1..n,
// worst cases kept. The base file fixes everything else (sensors, gusts, window, failures).
class StationKeepingSweep {
 public:
  struct Worst {
    int runs = 0;
    double control_max_m = 0;
    double control_rms_m = 0;
    double truth_max_m = 0;
    double truth_rms_m = 0;
    double depth_max_m = 0;
    double yaw_max_deg = 0;
    double held_fraction_min = 1;
    double time_saturated_max_s = 0;
    double energy_max_j = 0;
    std::string worst_truth_run;  // "direction D deg, seed S"
  };

  explicit StationKeepingSweep(Scenario base) : base_(std::move(base)) {}

  // The base scenario with its current turned to direction_deg (clockwise from north) and
  // the given seed.
  [[nodiscard]] Scenario variant(double direction_deg, std::uint64_t seed) const;
  // Runs directions (degrees) x seeds 1..seeds and folds the reports into the worst case.
  [[nodiscard]] Worst run(const std::vector<double>& directions_deg, int seeds) const;
  static void fold(Worst& w, const ScenarioReport& r, const std::string& run_name);

 private:
  Scenario base_;
};

}  // namespace scorpion::vehicle::scenario
