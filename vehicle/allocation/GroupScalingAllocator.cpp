#include "vehicle/allocation/GroupScalingAllocator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace scorpion::vehicle::allocation {

namespace {

using Input = GroupScalingAllocator::Input;

// ArduSub SUB_FRAME_VECTORED_6DOF: roll, pitch, yaw, throttle, forward, lateral per motor.
constexpr double kFactors[GroupScalingAllocator::kMotors][6] = {
    {0, 0, 1, 0, -1, 1},  {0, 0, -1, 0, -1, -1}, {0, 0, -1, 0, 1, 1}, {0, 0, 1, 0, 1, -1},
    {1, -1, 0, -1, 0, 0}, {-1, -1, 0, -1, 0, 0}, {1, 1, 0, -1, 0, 0}, {-1, 1, 0, -1, 0, 0},
};

// The wrench row each input drives: roll K, pitch M, yaw N, throttle Z, forward X, lateral Y.
constexpr int kAxisRow[6] = {3, 4, 5, 2, 0, 1};

constexpr Input kVertical[3] = {Input::kRoll, Input::kPitch, Input::kThrottle};
constexpr Input kHorizontal[3] = {Input::kYaw, Input::kForward, Input::kLateral};

void mix_group(const std::array<double, 6>& input, const Input (&group)[3],
               std::array<double, GroupScalingAllocator::kMotors>& out) {
  std::array<double, GroupScalingAllocator::kMotors> part{};
  double largest = 1.0;
  for (int m = 0; m < GroupScalingAllocator::kMotors; ++m) {
    for (Input a : group) {
      part[static_cast<std::size_t>(m)] += kFactors[m][a] * input[a];
    }
    largest = std::max(largest, std::abs(part[static_cast<std::size_t>(m)]));
  }
  for (std::size_t m = 0; m < part.size(); ++m) {
    out[m] += part[m] / largest;
  }
}

}  // namespace

GroupScalingAllocator::GroupScalingAllocator(const Effectiveness& b, PwmMapper mapper,
                                             const AllocationLimits& nominal, OutputModel model)
    : Allocator(b, std::move(mapper), nominal), model_(model) {
  if (size() != kMotors) {
    throw std::invalid_argument(
        "GroupScalingAllocator: ArduSub's vectored 6-DoF frame has 8 "
        "motors, the layout has " +
        std::to_string(size()));
  }
  unit_thrust_ = nominal.lower.cwiseAbs().cwiseMin(nominal.upper);
  for (int a = 0; a < 6; ++a) {
    double g = 0.0;
    for (int m = 0; m < kMotors; ++m) {
      g += effectiveness()(kAxisRow[a], m) * kFactors[m][a] * unit_thrust_(m);
    }
    if (!(std::abs(g) > 1e-9)) {
      throw std::invalid_argument("GroupScalingAllocator: input " + std::to_string(a) +
                                  " (roll pitch yaw throttle forward lateral) moves nothing on "
                                  "its axis: the layout does not match ArduSub's motor order");
    }
    gain_[static_cast<std::size_t>(a)] = g;
  }
}

std::array<double, GroupScalingAllocator::kMotors> GroupScalingAllocator::mix(
    const std::array<double, 6>& input) {
  std::array<double, kMotors> out{};
  mix_group(input, kVertical, out);
  mix_group(input, kHorizontal, out);
  for (double& o : out) {
    o = std::clamp(o, -1.0, 1.0);
  }
  return out;
}

std::array<double, 6> GroupScalingAllocator::inputs_for(const Wrench& tau_desired) const {
  std::array<double, 6> in{};
  for (int a = 0; a < 6; ++a) {
    in[static_cast<std::size_t>(a)] = tau_desired(kAxisRow[a]) / gain_[static_cast<std::size_t>(a)];
  }
  return in;
}

Allocator::SolveReport GroupScalingAllocator::solve(const Wrench& tau_desired,
                                                    const AllocationLimits& limits,
                                                    ThrustVector& f) {
  const std::array<double, kMotors> out = mix(inputs_for(tau_desired));
  f.resize(kMotors);
  for (int m = 0; m < kMotors; ++m) {
    const double o = out[static_cast<std::size_t>(m)];
    if (model_ == OutputModel::kLinearThrust) {
      f(m) = o * unit_thrust_(m);
    } else {
      // ArduSub flips a reversed motor's output around neutral (MOT_n_DIRECTION).
      const bool rev = mapper().reversed(m);
      const double thrust = mapper().table().thrust_at_pwm(1500.0 + 400.0 * (rev ? -o : o));
      f(m) = rev ? -thrust : thrust;
    }
  }
  f = f.cwiseMax(limits.lower).cwiseMin(limits.upper);
  return {0, AllocationStatus::kOptimal};
}

}  // namespace scorpion::vehicle::allocation
