#include "vehicle/control/Weathervane.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vehicle/core/Euler.hpp"

namespace scorpion::vehicle::control {

double Weathervane::update(const Eigen::Vector2d& steady_force_ned, double heading_sp_rad,
                           const allocation::HorizontalCapacity& envelope, double dt) {
  if (g_.turn_rate_deg_s <= 0) {
    engaged_ = false;
    return heading_sp_rad;
  }
  const double need = steady_force_ned.norm();
  const double best = envelope.max_n();
  if (best <= 0) return heading_sp_rad;
  // The force's bearing in NED, and where it falls on the body at the held heading.
  const double bearing = std::atan2(steady_force_ned.y(), steady_force_ned.x());
  const double here = envelope.along(core::wrap_pi(bearing - heading_sp_rad));
  // A turn is worth it only for a real gain: the envelope peaks sharply where a thruster's
  // axis lies, and a few degrees of gusty bearing off a peak must not start a turn.
  const bool weak_here = here * g_.worthwhile_gain < best;
  if (engaged_ && need < g_.release_fraction * best) engaged_ = false;
  // Only when it needs the margin and a turn would give it: a vehicle whose strong side already
  // faces the current keeps its heading, whatever the gusts do to the force's bearing.
  bool retarget = false;
  if (!engaged_ && need > g_.engage_fraction * here && weak_here) engaged_ = retarget = true;
  if (engaged_ && weak_here) retarget = true;
  if (!engaged_) return heading_sp_rad;

  if (retarget) {
    // The nearest peak of the envelope that is nearly as strong as the best.
    double least_turn = 1e9;
    constexpr int n = allocation::HorizontalCapacity::kDirections;
    for (int k = 0; k < n; ++k) {
      const double f = envelope.at(k);
      const bool peak = f >= envelope.at((k + n - 1) % n) && f >= envelope.at((k + 1) % n);
      if (!peak || f < g_.near_best * best) continue;
      const double heading = bearing - allocation::HorizontalCapacity::angle_of(k);
      const double turn = core::wrap_pi(heading - heading_sp_rad);
      if (std::abs(turn) < std::abs(least_turn)) least_turn = turn;
    }
    if (least_turn < 1e9) target_rad_ = core::wrap_pi(heading_sp_rad + least_turn);
  }
  const double max_step = g_.turn_rate_deg_s * (std::numbers::pi / 180) * dt;
  const double turn = core::wrap_pi(target_rad_ - heading_sp_rad);
  return core::wrap_pi(heading_sp_rad + std::clamp(turn, -max_step, max_step));
}

}  // namespace scorpion::vehicle::control
