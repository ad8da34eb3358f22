#pragma once

#include <array>
#include <cstdint>

#include "vehicle/control/ControlMode.hpp"
#include "vehicle/control/ControlTuning.hpp"
#include "vehicle/control/PilotInput.hpp"
#include "vehicle/control/YawSweep.hpp"
#include "vehicle/sim/faults/FaultKind.hpp"

namespace scorpion::vehicle::control {

// A request from the network side, applied by the control loop at the start of a cycle.
struct ControlCommand {
  enum class Kind {
    kInput,  // a pilot snapshot
    kArm,
    kDisarm,
    kSetMode,
    kPilotChanged,        // a new pilot took the lease: fresh sequence numbers, neutral until input
    kPilotLost,           // the pilot's socket closed or its lease ran out: neutral now
    kSetThrusterEnabled,  // take a failed thruster out of the plan, or put it back
    kSetTuning,           // new live parameters (gains, limits, shaping), all at once
    kSetFault,            // the simulator: inject a fault (fault, fault_params)
    kClearFault,          // the simulator: clear a fault
    kStartSweep,          // the photosphere's yaw sweep (sweep), in station keeping
    kAbortSweep,
  };
  Kind kind = Kind::kInput;
  std::uint64_t id = 0;  // echoed in the ControlEvent that answers it (0 = no answer wanted)
  ControlMode mode = ControlMode::kManual;
  PilotInput input{};
  int thruster = -1;  // kSetThrusterEnabled: output index
  bool enabled = true;
  ControlTuning tuning{};                                        // kSetTuning
  sim::faults::FaultKind fault = sim::faults::FaultKind::kLeak;  // kSetFault, kClearFault
  std::array<double, 2> fault_params{};
  YawSweepConfig sweep{};  // kStartSweep
};

}  // namespace scorpion::vehicle::control
