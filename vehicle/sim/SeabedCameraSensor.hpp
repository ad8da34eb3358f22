#pragma once

#include <cstdint>

#include "vehicle/core/VehicleState.hpp"
#include "vehicle/sim/RigidBodySim.hpp"

namespace scorpion::vehicle::sim {

// The down-looking camera and the visual odometry behind it as a sensor of the simulator: an
// interface, so that the physics and the control path never link the renderer
// (sim::camera::SeabedOdometer renders and measures). Called on the control-loop thread.
class SeabedCameraSensor {
 public:
  virtual ~SeabedCameraSensor() = default;
  // Fills the visual_* fields of out for time t_ns: the truth is what the camera sees, out's
  // measured attitude and depth (already sampled) are what the odometry is told.
  virtual void sample(std::int64_t t_ns, const BodyState& truth, core::VehicleState& out) = 0;
};

}  // namespace scorpion::vehicle::sim
