#pragma once

#include <array>
#include <vector>

namespace scorpion::vehicle::photosphere {

// Where two warped frames overlap on the sphere: how many pixels, and each frame's mean colour
// (B, G, R, 0-255) over them.
struct Overlap {
  int i = 0;
  int j = 0;
  double pixels = 0;
  std::array<double, 3> mean_i{};
  std::array<double, 3> mean_j{};
};

// Exposure compensation: one gain per frame and colour channel so that overlaps agree (the
// camera's auto-exposure and white balance change as the sweep turns towards and away from the
// light), by least squares over every overlap with a pull towards gain 1 (Brown and Lowe's
// formulation, solved per channel). Pure.
class ExposureGains {
 public:
  // sigma_intensity: the expected spread of the overlap means (0-255); sigma_gain: how far a
  // gain may stray from 1 (0.3: a camera's auto exposure swings by about a third between the
  // sweep's bright and dark sides; Brown and Lowe's 0.1 leaves half of a 20 % step in place).
  explicit ExposureGains(double sigma_intensity = 10.0, double sigma_gain = 0.3)
      : sigma_n_(sigma_intensity), sigma_g_(sigma_gain) {}

  [[nodiscard]] std::vector<std::array<double, 3>> solve(
      int frames, const std::vector<Overlap>& overlaps) const;

 private:
  double sigma_n_;
  double sigma_g_;
};

}  // namespace scorpion::vehicle::photosphere
