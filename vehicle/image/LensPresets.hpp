#pragma once

#include <array>

namespace scorpion::vehicle::image {

// The lenses of the vehicle's two cameras behind their flat acrylic ports, as Brown-Conrady
// coefficients (k1, k2, p1, p2, k3): the simulator renders through them and the default camera
// settings publish them until a calibration replaces them. A flat port adds pincushion that
// cancels part of a wide lens's barrel, so what is left is a moderate barrel, stronger on the
// wide lens, with a little decentring (the lens a fraction of a millimetre off the port's axis).
struct LensPresets {
  // Pi Camera 3 (66 deg horizontal under water): a mild barrel, about 2 % at the corners.
  static constexpr std::array<double, 5> pi_camera3_flat_port() {
    return {-0.060, 0.012, 0.0003, -0.0002, 0.0};
  }
  // Pi Camera 3 Wide (102 deg horizontal under water): a clear barrel, about 17 % at the
  // corners, the kind calibration must correct before anything is measured near the edges.
  static constexpr std::array<double, 5> pi_camera3_wide_flat_port() {
    return {-0.160, 0.035, 0.0006, -0.0004, 0.0};
  }
};

}  // namespace scorpion::vehicle::image
