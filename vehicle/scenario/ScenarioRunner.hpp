#pragma once

#include <vector>

#include "vehicle/control/ControlLoopConfig.hpp"

#include "vehicle/scenario/Scenario.hpp"
#include "vehicle/scenario/ScenarioReport.hpp"
#include "vehicle/scenario/TraceRow.hpp"

namespace scorpion::vehicle::scenario {

// Runs a scenario at full speed on a ManualClock through the real ControlLoop, AllocationStage
// and SimBackend (the same code scorpiond runs): the scripted pilot sends stick snapshots every
// cycle and commands through the loop's queue, the scripted sea changes the simulator.
class ScenarioRunner {
 public:
  // control: the loop's gains and navigation settings (its rate comes from the scenario).
  explicit ScenarioRunner(Scenario scenario, const control::ControlLoopConfig& control = {})
      : sc_(std::move(scenario)), control_(control) {}

  // trace (optional) receives a row at the scenario's trace_hz.
  ScenarioReport run(std::vector<TraceRow>* trace = nullptr) const;
  [[nodiscard]] const Scenario& scenario() const { return sc_; }

 private:
  Scenario sc_;
  control::ControlLoopConfig control_;
};

}  // namespace scorpion::vehicle::scenario
