#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace scorpion::vehicle::sim {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Fossen 6-DoF coefficients of the hull, body FRD about the centre of origin (CO), SI units.
// Added-mass and damping coefficients are stored as positive magnitudes (Fossen's -X_udot,
// -X_u, -X_u|u|, ...), in the order X Y Z K M N.
struct HydroParams {
  std::string name;
  double mass_kg = 0;
  double buoyancy_n = 0;                                    // fully submerged
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Zero();  // Ix Iy Iz about the CO
  Eigen::Vector3d r_g_m = Eigen::Vector3d::Zero();          // centre of gravity
  Eigen::Vector3d r_b_m = Eigen::Vector3d::Zero();          // centre of buoyancy
  Vector6d added_mass = Vector6d::Zero();
  Vector6d linear_damping = Vector6d::Zero();
  Vector6d quadratic_damping = Vector6d::Zero();
  double hull_height_m = 0.28;  // HyDRA Scorpion chassis height: sets the floating draft
  double gravity_m_s2 = 9.80665;

  [[nodiscard]] double weight_n() const { return mass_kg * gravity_m_s2; }
  [[nodiscard]] Matrix6d rigid_body_mass_matrix() const;
  [[nodiscard]] Matrix6d added_mass_matrix() const;

  // Throws std::invalid_argument naming the field when a coefficient is unusable.
  void validate() const;

  // BlueROV2 Heavy, von Benzon et al. 2022 (J. Mar. Sci. Eng.), scaled to the Scorpion.
  static HydroParams von_benzon_2022();
  // BlueROV2 Heavy, Wu 2018 thesis, scaled the same way: the low-damping robustness case.
  static HydroParams wu_2018();
  // Throws std::invalid_argument naming the preset and listing the known ones.
  static HydroParams preset(const std::string& preset_name);
  static std::vector<std::string> preset_names();
};

}  // namespace scorpion::vehicle::sim
