#pragma once

#include <Eigen/Core>

#include "vehicle/allocation/ThrusterLayout.hpp"

namespace scorpion::vehicle::allocation {

using Wrench = Eigen::Matrix<double, 6, 1>;  // X Y Z (N), K M N (N m), body FRD
// Fixed maximum size: no heap allocation in the control loop.
using Effectiveness =
    Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, core::kMaxThrusters>;
using ThrustVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, core::kMaxThrusters, 1>;

// B maps thrusts to the body wrench, tau = B f: column i is [axis_i; position_i x axis_i].
// A pure function of the geometry; disabled thrusters still get their column (the
// allocator bounds them to zero), so indices never shift.
Effectiveness effectiveness_matrix(const ThrusterLayout& layout);

}  // namespace scorpion::vehicle::allocation
