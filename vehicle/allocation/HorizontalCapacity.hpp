#pragma once

#include <array>

#include "vehicle/allocation/AllocationLimits.hpp"
#include "vehicle/allocation/BvlsAllocator.hpp"

namespace scorpion::vehicle::allocation {

// The largest horizontal force the thrusters can hold along each body direction while every
// other axis (heave, roll, pitch, yaw) stays at zero: the vehicle's polar force envelope. It
// is uneven once a thruster is out, which is what the weathervane reads to turn the strong
// side into the current. Each direction is found by bisection on the exact BVLS allocation:
// a force is holdable when the allocator reaches it on every axis to within 0.2 % of that
// axis's capacity. Refreshing one direction costs about 16 solves (tens of us), so the
// control loop refreshes one per cycle after a change instead of all 36 at once.
class HorizontalCapacity {
 public:
  static constexpr int kDirections = 36;  // every 10 deg, clockwise from the bow

  // Computes the whole envelope for these limits (at start-up; may allocate).
  HorizontalCapacity(const Effectiveness& b, const PwmMapper& mapper,
                     const AllocationLimits& limits);

  // New limits (a thruster disabled or enabled): the envelope is refreshed by later steps.
  void restart(const AllocationLimits& limits);
  // Refreshes one stale direction; returns false when none was stale. No heap.
  bool step();
  [[nodiscard]] bool fresh() const { return next_ >= kDirections; }

  // N along the body direction at angle_rad (0 = forward, pi/2 = starboard), interpolated.
  [[nodiscard]] double along(double angle_rad) const;
  [[nodiscard]] double at(int k) const { return force_n_[static_cast<std::size_t>(k)]; }
  [[nodiscard]] static double angle_of(int k);
  [[nodiscard]] double max_n() const;

 private:
  double solve_direction(int k);

  Effectiveness b_;
  AllocationLimits limits_;
  BvlsAllocator allocator_;
  Wrench tolerance_ = Wrench::Zero();
  double upper_bound_n_ = 0;
  std::array<double, kDirections> force_n_{};
  int next_ = kDirections;
};

}  // namespace scorpion::vehicle::allocation
