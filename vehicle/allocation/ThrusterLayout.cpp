#include "vehicle/allocation/ThrusterLayout.hpp"

#include <cmath>
#include <stdexcept>

namespace scorpion::vehicle::allocation {

void ThrusterLayout::validate() const {
  if (thrusters.empty()) throw std::invalid_argument("thrusters: the layout has no thruster");
  if (size() > core::kMaxThrusters) {
    throw std::invalid_argument("thrusters: " + std::to_string(size()) +
                                " thrusters given, at most " + std::to_string(core::kMaxThrusters) +
                                " are supported");
  }
  for (int i = 0; i < size(); ++i) {
    const auto& t = thrusters[static_cast<std::size_t>(i)];
    const double n = std::hypot(t.axis[0], t.axis[1], t.axis[2]);
    if (!(std::abs(n - 1.0) < 1e-6)) {
      throw std::invalid_argument("thrusters[" + std::to_string(i) +
                                  "].axis: must be a unit vector (its length is " +
                                  std::to_string(n) + ")");
    }
    for (double p : t.position_m) {
      if (!std::isfinite(p) || std::abs(p) > 5.0) {
        throw std::invalid_argument(
            "thrusters[" + std::to_string(i) +
            "].position_m: each coordinate must be finite and within +-5 m");
      }
    }
  }
}

ThrusterLayout vectored_6dof_layout() {
  const double s = std::sqrt(0.5);
  // Horizontal thrusters at (+-0.156, +-0.111, 0.085) m, 45 deg; vertical ones at
  // (+-0.12, +-0.218, 0) m. Positive vertical thrust pushes the hull down (+z in NED).
  ThrusterLayout l;
  l.thrusters = {
      {"T1 front-right horizontal", {0.156, 0.111, 0.085}, {-s, s, 0}, false, true},
      {"T2 front-left horizontal", {0.156, -0.111, 0.085}, {-s, -s, 0}, false, true},
      {"T3 rear-right horizontal", {-0.156, 0.111, 0.085}, {s, s, 0}, false, true},
      {"T4 rear-left horizontal", {-0.156, -0.111, 0.085}, {s, -s, 0}, false, true},
      {"T5 front-right vertical", {0.12, 0.218, 0.0}, {0, 0, 1}, false, true},
      {"T6 front-left vertical", {0.12, -0.218, 0.0}, {0, 0, 1}, false, true},
      {"T7 rear-right vertical", {-0.12, 0.218, 0.0}, {0, 0, 1}, false, true},
      {"T8 rear-left vertical", {-0.12, -0.218, 0.0}, {0, 0, 1}, false, true},
  };
  return l;
}

}  // namespace scorpion::vehicle::allocation
