#pragma once

#include <Eigen/Core>

#include "vehicle/allocation/HorizontalCapacity.hpp"

namespace scorpion::vehicle::control {

struct WeathervaneGains {
  // It turns the vehicle once the steady force it needs exceeds this share of what the
  // thrusters can hold in that body direction (so a gust of about twice the steady force's
  // growth still fits), and lets go below release_fraction of the best direction's capacity.
  double engage_fraction = 0.5;
  double release_fraction = 0.25;
  double turn_rate_deg_s = 6.0;  // how fast the held heading turns; 0 turns the weathervane off
  // It turns only when the best direction holds this many times what the held heading does,
  // and then to the nearest peak of the envelope within near_best of the best.
  double worthwhile_gain = 1.2;
  double near_best = 0.95;
};

// Station keeping with a lopsided force envelope (a thruster out) or a strong current: turns
// the held heading so that the steady force the station keeper needs (its integrators: the
// current's drag) points along the body direction where the thrusters are strongest. A real
// ROV pilot does this by hand ("put the bow into the current"); here it follows the estimate.
// Pure: no clock, no allocation.
class Weathervane {
 public:
  explicit Weathervane(const WeathervaneGains& g = {}) : g_(g) {}
  void set_gains(const WeathervaneGains& g) { g_ = g; }
  void reset() {
    engaged_ = false;
    target_rad_ = 0;
  }

  // The heading to hold this cycle, moved from heading_sp_rad toward the best heading for
  // steady_force_ned (N, north/east) at the turn rate while engaged; unchanged otherwise.
  double update(const Eigen::Vector2d& steady_force_ned, double heading_sp_rad,
                const allocation::HorizontalCapacity& envelope, double dt);

  [[nodiscard]] bool engaged() const { return engaged_; }
  [[nodiscard]] double target_rad() const { return target_rad_; }

 private:
  WeathervaneGains g_;
  bool engaged_ = false;
  double target_rad_ = 0;
};

}  // namespace scorpion::vehicle::control
