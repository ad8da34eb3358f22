#include "vehicle/photosphere/ExposureGains.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace scorpion::vehicle::photosphere {

std::vector<std::array<double, 3>> ExposureGains::solve(
    int frames, const std::vector<Overlap>& overlaps) const {
  std::vector<std::array<double, 3>> gains(static_cast<std::size_t>(frames), {1.0, 1.0, 1.0});
  if (frames <= 0) return gains;
  const double wn = 1 / (sigma_n_ * sigma_n_), wg = 1 / (sigma_g_ * sigma_g_);
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(frames, frames);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(frames);
    for (const auto& o : overlaps) {
      if (o.i < 0 || o.j < 0 || o.i >= frames || o.j >= frames || o.i == o.j) continue;
      const double n = o.pixels, ii = o.mean_i[static_cast<std::size_t>(c)],
                   ij = o.mean_j[static_cast<std::size_t>(c)];
      // d/dg of n [ wn (g_i I_i - g_j I_j)^2 + wg ((1 - g_i)^2 + (1 - g_j)^2) ]
      a(o.i, o.i) += n * (wn * ii * ii + wg);
      a(o.j, o.j) += n * (wn * ij * ij + wg);
      a(o.i, o.j) -= n * wn * ii * ij;
      a(o.j, o.i) -= n * wn * ii * ij;
      b[o.i] += n * wg;
      b[o.j] += n * wg;
    }
    for (int k = 0; k < frames; ++k) {
      if (a(k, k) == 0) {  // overlaps nothing: leave it as it is
        a(k, k) = 1;
        b[k] = 1;
      }
    }
    const Eigen::VectorXd g = a.ldlt().solve(b);
    for (int k = 0; k < frames; ++k) {
      gains[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)] = g[k];
    }
  }
  return gains;
}

}  // namespace scorpion::vehicle::photosphere
