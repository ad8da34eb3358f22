#include "vehicle/control/StickShaper.hpp"

#include <algorithm>
#include <cmath>

namespace scorpion::vehicle::control {

double StickShaper::shape(double x) const {
  if (!std::isfinite(x)) return 0.0;
  x = std::clamp(x, -1.0, 1.0);
  const double m = std::abs(x);
  if (m <= dead_zone_) return 0.0;
  const double u = (m - dead_zone_) / (1.0 - dead_zone_);
  const double y = (1.0 - expo_) * u + expo_ * u * u * u;
  return std::copysign(y, x);
}

bool StickShaper::outside_dead_zone(double x) const {
  return std::isfinite(x) && std::abs(x) > dead_zone_;
}

}  // namespace scorpion::vehicle::control
