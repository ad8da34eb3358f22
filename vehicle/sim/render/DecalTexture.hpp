#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "vehicle/sim/render/Scene.hpp"

namespace scorpion::vehicle::sim::render {

// A flat thing on the seabed (a marker, a panel with its cracks) rasterised once at 2 mm per
// texel, with premultiplied alpha and a transparent border so that bilinear sampling gives
// anti-aliased edges. Local frame: x along the object's length (texel columns), y along its
// width (rows), origin at its centre.
class DecalTexture {
 public:
  static constexpr double kTexelM = 0.002;

  static DecalTexture from_marker(const Marker& marker);
  static DecalTexture from_panel(const CrackedPanel& panel, std::uint64_t seed);
  static DecalTexture from_chessboard(const Chessboard& board);

  [[nodiscard]] double length_m() const { return length_m_; }
  [[nodiscard]] double width_m() const { return width_m_; }
  // Alpha at local (x, y) metres; bgr gets the premultiplied linear albedo. 0 outside.
  float sample(double x_m, double y_m, float* bgr) const {
    const double u = x_m / kTexelM + cols_ * 0.5 - 0.5;
    const double v = y_m / kTexelM + rows_ * 0.5 - 0.5;
    if (!(u >= 0 && v >= 0 && u < cols_ - 1 && v < rows_ - 1)) return 0;
    const int iu = static_cast<int>(u), iv = static_cast<int>(v);
    const auto au = static_cast<float>(u - iu), av = static_cast<float>(v - iv);
    const float* p0 = &texels_[(static_cast<std::size_t>(iv) * cols_ + iu) * 4];
    const float* p1 = p0 + static_cast<std::size_t>(cols_) * 4;
    const float w00 = (1 - au) * (1 - av), w01 = au * (1 - av), w10 = (1 - au) * av, w11 = au * av;
    for (int c = 0; c < 3; ++c)
      bgr[c] = w00 * p0[c] + w01 * p0[4 + c] + w10 * p1[c] + w11 * p1[4 + c];
    return w00 * p0[3] + w01 * p0[7] + w10 * p1[3] + w11 * p1[7];
  }

 private:
  DecalTexture(double length_m, double width_m);

  double length_m_;
  double width_m_;
  int cols_;
  int rows_;
  std::vector<float> texels_;  // rows_ x cols_ x (b, g, r, alpha), premultiplied
};

}  // namespace scorpion::vehicle::sim::render
