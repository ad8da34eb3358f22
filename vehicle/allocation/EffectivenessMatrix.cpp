#include "vehicle/allocation/EffectivenessMatrix.hpp"

#include <Eigen/Geometry>

namespace scorpion::vehicle::allocation {

Effectiveness effectiveness_matrix(const ThrusterLayout& layout) {
  Effectiveness b(6, layout.size());
  for (int i = 0; i < layout.size(); ++i) {
    const auto& t = layout.thrusters[static_cast<std::size_t>(i)];
    const Eigen::Vector3d r(t.position_m[0], t.position_m[1], t.position_m[2]);
    const Eigen::Vector3d a(t.axis[0], t.axis[1], t.axis[2]);
    b.block<3, 1>(0, i) = a;
    b.block<3, 1>(3, i) = r.cross(a);
  }
  return b;
}

}  // namespace scorpion::vehicle::allocation
