#include "vehicle/sim/render/ObjectPainter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace scorpion::vehicle::sim::render {
namespace {
constexpr double kPi = std::numbers::pi;

// Integer pixel bounds of a rectangle already clipped to the image.
struct PixelSpan {
  int u0, u1, v0, v1;  // inclusive
};
PixelSpan span_of(const FrameTarget& f, const ScreenRect& r) {
  return {std::max(0, static_cast<int>(std::floor(r.x0))),
          std::min(f.k->width - 1, static_cast<int>(std::ceil(r.x1))),
          std::max(0, static_cast<int>(std::floor(r.y0))),
          std::min(f.k->height - 1, static_cast<int>(std::ceil(r.y1)))};
}

// Nearest positive hit of a ray (unit direction) with coaxial cylinders along local x.
bool hit_parts(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
               std::span<const CylinderPart> parts, double& t_hit, Eigen::Vector3d& n_hit,
               bool& on_cap, double& cap_rho) {
  bool found = false;
  t_hit = std::numeric_limits<double>::infinity();
  const double a = d.y() * d.y() + d.z() * d.z();
  for (const auto& p : parts) {
    const double r2 = p.radius * p.radius;
    if (a > 1e-12) {
      const double b = o.y() * d.y() + o.z() * d.z();
      const double c = o.y() * o.y() + o.z() * o.z() - r2;
      const double disc = b * b - a * c;
      if (disc >= 0) {
        const double t = (-b - std::sqrt(disc)) / a;
        const double x = o.x() + t * d.x();
        if (t > 1e-4 && t < t_hit && x >= p.x0 && x <= p.x1) {
          t_hit = t;
          n_hit = Eigen::Vector3d(0, o.y() + t * d.y(), o.z() + t * d.z()) / p.radius;
          on_cap = false;
          found = true;
        }
      }
    }
    if (std::abs(d.x()) > 1e-12) {
      for (const double xc : {p.x0, p.x1}) {
        const double t = (xc - o.x()) / d.x();
        if (t <= 1e-4 || t >= t_hit) continue;
        const double y = o.y() + t * d.y(), z = o.z() + t * d.z();
        const double rho2 = y * y + z * z;
        if (rho2 > r2) continue;
        t_hit = t;
        n_hit = Eigen::Vector3d(xc == p.x0 ? -1 : 1, 0, 0);
        on_cap = true;
        cap_rho = std::sqrt(rho2) / p.radius;
        found = true;
      }
    }
  }
  return found;
}

struct Layer {
  double t;
  float j[3];
  float alpha;
};
}  // namespace

void ObjectPainter::decal(FrameTarget& f, const DecalTexture& tex, const Eigen::Vector2d& centre_ne,
                          double yaw_rad, double plane_depth_m, const ScreenRect& rect) {
  const Eigen::Vector3d& c = f.pose.position_ned;
  const double h = plane_depth_m - c.z();
  if (h <= 0) return;  // the camera is below the plane: it sees the decal's underside (none)
  const PixelSpan s = span_of(f, rect);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  const Rgb3 e = f.water->ambient(plane_depth_m);
  const int w = f.k->width;
  for (int v = s.v0; v <= s.v1; ++v) {
    for (int u = s.u0; u <= s.u1; ++u) {
      const int i = v * w + u;
      const Eigen::Vector3d d = f.direction(i);
      if (d.z() <= 1e-9) continue;
      const double t = h / d.z();
      const double range = t * static_cast<double>(f.ray_norm[i]);
      if (range > static_cast<double>(f.depth[i]) + 1e-3) continue;
      // The decal's local coordinates where pixel j's ray meets the plane.
      const auto local = [&](int j, Eigen::Vector2d& out) {
        const Eigen::Vector3d dj = f.direction(j);
        if (dj.z() <= 1e-9) return false;
        const double tj = h / dj.z();
        const double dn = c.x() + tj * dj.x() - centre_ne.x();
        const double de = c.y() + tj * dj.y() - centre_ne.y();
        out = {cy * dn + sy * de, -sy * dn + cy * de};
        return true;
      };
      Eigen::Vector2d at, next_u, next_v;
      local(i, at);
      // The pixel's footprint on the plane (to the next pixel across and down).
      const bool right = u + 1 < w, down = v + 1 < f.k->height;
      if (!local(right ? i + 1 : i - 1, next_u) || !local(down ? i + w : i - w, next_v)) continue;
      const Eigen::Vector2d step_u = right ? next_u - at : at - next_u;
      const Eigen::Vector2d step_v = down ? next_v - at : at - next_v;
      float alb[3] = {0, 0, 0};
      float alpha = tex.sample(at.x(), at.y(), alb);
      // A camera's pixel integrates the light over its area; one ray per pixel draws a
      // decal's outline as stairs whose steps fall where the pixel grid does, not where the
      // edge is (a corner then lands up to half a pixel off, 2 % of a 25 px length). Where the
      // outline runs through the pixel's footprint (its corners' coverage differs from its
      // centre's), the pixel is the mean of 4 x 4 samples over it. The texture inside (the
      // chessboard's squares, the panel's cracks) is still one sample per pixel: the crack
      // detector's figures in docs/benchmarks.md are on that.
      bool uniform = true;
      for (const double su : {-0.5, 0.5}) {
        for (const double sv : {-0.5, 0.5}) {
          const Eigen::Vector2d q = at + su * step_u + sv * step_v;
          float corner[3] = {0, 0, 0};
          uniform = uniform && std::abs(tex.sample(q.x(), q.y(), corner) - alpha) < 0.02f;
        }
      }
      if (!uniform) {
        float sum[3] = {0, 0, 0};
        float sum_a = 0;
        for (int a = 0; a < 4; ++a) {
          for (int b = 0; b < 4; ++b) {
            const Eigen::Vector2d q =
                at + ((a + 0.5) / 4 - 0.5) * step_u + ((b + 0.5) / 4 - 0.5) * step_v;
            float one[3] = {0, 0, 0};
            sum_a += tex.sample(q.x(), q.y(), one);
            for (int ch = 0; ch < 3; ++ch) sum[ch] += one[ch];
          }
        }
        alpha = sum_a / 16;
        for (int ch = 0; ch < 3; ++ch) alb[ch] = sum[ch] / 16;
      }
      if (alpha <= 1e-3f) continue;
      float j[3];
      for (int ch = 0; ch < 3; ++ch) {
        j[ch] = static_cast<float>(static_cast<double>(alb[ch] / alpha) * e[ch] * f.exposure);
      }
      f.paint(i, j, alpha, range,
              FrameTarget::veil_factor(-d.z() / static_cast<double>(f.ray_norm[i])));
      if (alpha > 0.5f) f.depth[i] = static_cast<float>(range);
    }
  }
}

void ObjectPainter::solid(FrameTarget& f, const OrientedBox& frame,
                          std::span<const CylinderPart> parts, const SolidLook& look,
                          const ScreenRect& rect) {
  const PixelSpan s = span_of(f, rect);
  const Eigen::Matrix3d to_local = frame.axes.transpose();
  const Eigen::Vector3d o = to_local * (f.pose.position_ned - frame.centre);
  const Eigen::Vector3d up_local = to_local * Eigen::Vector3d(0, 0, -1);
  const float albedo[3] = {static_cast<float>(look.albedo[0]), static_cast<float>(look.albedo[1]),
                           static_cast<float>(look.albedo[2])};
  const int w = f.k->width;
  for (int v = s.v0; v <= s.v1; ++v) {
    for (int u = s.u0; u <= s.u1; ++u) {
      const int i = v * w + u;
      const auto nrm = static_cast<double>(f.ray_norm[i]);
      const Eigen::Vector3d world = f.direction(i);
      const Eigen::Vector3d d = to_local * world / nrm;
      double t = 0, rho = 0;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      bool cap = false;
      if (!hit_parts(o, d, parts, t, n, cap, rho)) continue;
      if (t > static_cast<double>(f.depth[i])) continue;
      const double facing_up = n.dot(up_local);
      double shade = 0.45 + 0.55 * std::max(0.0, facing_up) + 0.1 * facing_up;
      if (cap && look.hollow_ends && rho < 0.85) shade *= 0.12;  // looking into the bore
      const Eigen::Vector3d half_vec = (up_local - d).normalized();
      const double spec = look.specular * std::pow(std::max(0.0, n.dot(half_vec)), 30.0);
      const double depth_m = (frame.centre + frame.axes * (o + t * d)).z();
      float j[3];
      f.lit(albedo, depth_m, shade, j);
      const Rgb3 e = f.water->ambient(depth_m);
      for (int ch = 0; ch < 3; ++ch) j[ch] += static_cast<float>(spec * e[ch] * f.exposure);
      const double up = -world.z() / nrm;
      f.paint(i, j, look.opacity, t, FrameTarget::veil_factor(up));
      f.depth[i] = static_cast<float>(t);
    }
  }
}

void ObjectPainter::jellyfish(FrameTarget& f, const Jellyfish& jf, const JellyfishState& s,
                              double t_s, const ScreenRect& rect) {
  const PixelSpan span = span_of(f, rect);
  const Eigen::Vector3d o = f.pose.position_ned - s.rim_centre_ned;
  const double r = s.bell_radius_m, h = s.bell_height_m, arms = s.arms_length_m();
  const Rgb3 e = f.water->ambient(s.rim_centre_ned.z());
  const int w = f.k->width;
  auto radiance = [&](const Albedo& a, double k, float* j) {
    for (int ch = 0; ch < 3; ++ch) j[ch] = static_cast<float>(a[ch] * e[ch] * f.exposure * k);
  };
  const Albedo gonad{0.80, 0.45, 0.85};
  const double t_anim = std::isfinite(t_s) ? t_s : 0.0;
  for (int v = span.v0; v <= span.v1; ++v) {
    for (int u = span.u0; u <= span.u1; ++u) {
      const int i = v * w + u;
      const auto nrm = static_cast<double>(f.ray_norm[i]);
      const Eigen::Vector3d d = f.direction(i) / nrm;
      std::array<Layer, 8> layers{};
      int count = 0;
      // The bell: the upper half (z <= 0, NED) of an ellipsoid with semi-axes r, r, h.
      const Eigen::Vector3d os(o.x() / r, o.y() / r, o.z() / h),
          ds(d.x() / r, d.y() / r, d.z() / h);
      const double a = ds.squaredNorm(), b = os.dot(ds), c = os.squaredNorm() - 1;
      const double disc = b * b - a * c;
      if (disc >= 0) {
        const double sq = std::sqrt(disc);
        for (const double t : {(-b - sq) / a, (-b + sq) / a}) {
          const Eigen::Vector3d p = o + t * d;
          if (t <= 1e-3 || p.z() > 0) continue;
          const Eigen::Vector3d n =
              Eigen::Vector3d(p.x() / (r * r), p.y() / (r * r), p.z() / (h * h)).normalized();
          const double grazing = 1 - std::abs(n.dot(d));
          Layer& l = layers[static_cast<std::size_t>(count++)];
          l.t = t;
          l.alpha = static_cast<float>(0.16 + 0.55 * grazing * grazing * grazing);
          radiance(jf.colour, 1.1 + 0.3 * grazing, l.j);
          const double rho = std::hypot(p.x(), p.y()) / r;
          const double phi = std::atan2(p.y(), p.x());
          if (rho > 0.16 && rho < 0.42 && std::cos(4 * phi) > 0.25) {
            radiance(gonad, 1.0, l.j);  // the four horseshoe gonads of Aurelia
            l.alpha = 0.55f;
          } else if (p.z() > -0.1 * h) {
            l.alpha = std::max(l.alpha, 0.45f);  // the thicker bell margin
          }
        }
      }
      // Fringe tentacles (a shell just inside the rim) and oral arms (near the axis).
      struct Shell {
        double radius, length;
        bool arms;
      };
      for (const Shell sh : {Shell{0.96 * r, 0.55 * arms, false}, Shell{0.22 * r, arms, true}}) {
        const double a2 = d.x() * d.x() + d.y() * d.y();
        if (a2 < 1e-12) continue;
        const double b2 = o.x() * d.x() + o.y() * d.y();
        const double c2 = o.x() * o.x() + o.y() * o.y() - sh.radius * sh.radius;
        const double disc2 = b2 * b2 - a2 * c2;
        if (disc2 < 0) continue;
        const double sq = std::sqrt(disc2);
        for (const double t : {(-b2 - sq) / a2, (-b2 + sq) / a2}) {
          const Eigen::Vector3d p = o + t * d;
          if (t <= 1e-3 || p.z() < 0 || p.z() > sh.length) continue;
          const double phi = std::atan2(p.y(), p.x());
          const double z = p.z() / r;
          bool on = false;
          float alpha = 0;
          if (sh.arms) {
            on = std::cos(4 * phi + 1.5 * std::sin(3 * z + 0.7 * t_anim)) > 0.35;
            alpha = static_cast<float>(0.45 * (1 - 0.6 * p.z() / sh.length));
          } else {
            const double k = 40 * phi / (2 * kPi) + 0.4 * std::sin(5 * z + 1.3 * t_anim);
            on = k - std::floor(k) < 0.22;
            alpha = static_cast<float>(0.35 * (1 - p.z() / sh.length));
          }
          if (!on || count >= static_cast<int>(layers.size())) continue;
          Layer& l = layers[static_cast<std::size_t>(count++)];
          l.t = t;
          l.alpha = alpha;
          radiance(sh.arms ? gonad : jf.colour, 1.0, l.j);
        }
      }
      if (count == 0) continue;
      // Far to near (an insertion sort: at most a handful of layers).
      for (int a1 = 1; a1 < count; ++a1) {
        for (int b1 = a1; b1 > 0 && layers[static_cast<std::size_t>(b1 - 1)].t <
                                        layers[static_cast<std::size_t>(b1)].t;
             --b1) {
          std::swap(layers[static_cast<std::size_t>(b1 - 1)], layers[static_cast<std::size_t>(b1)]);
        }
      }
      const float veil = FrameTarget::veil_factor(-d.z());
      for (int k = 0; k < count; ++k) {
        const Layer& l = layers[static_cast<std::size_t>(k)];
        if (l.t > static_cast<double>(f.depth[i])) continue;
        f.paint(i, l.j, l.alpha, l.t, veil);
      }
    }
  }
}

}  // namespace scorpion::vehicle::sim::render
