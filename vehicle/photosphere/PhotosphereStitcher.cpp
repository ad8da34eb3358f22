#include "vehicle/photosphere/PhotosphereStitcher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/stitching/detail/autocalib.hpp>

#include "vehicle/photosphere/BundleAdjuster.hpp"
#include "vehicle/photosphere/EquirectProjection.hpp"
#include "vehicle/photosphere/FeatureFinder.hpp"
#include "vehicle/photosphere/PairMatcher.hpp"
#include "vehicle/photosphere/RotationRansac.hpp"
#include "vehicle/photosphere/SphereBlender.hpp"
#include "vehicle/photosphere/SphereWarper.hpp"

namespace scorpion::vehicle::photosphere {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A verified pair: its matches as centred, undistorted pixels.
struct VerifiedPair {
  int i = 0;
  int j = 0;
  Eigen::Matrix3d r_ij;  // ray in i = r_ij * ray in j
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> inliers;
};

Eigen::Vector3d ray_of(const Eigen::Vector2d& x, double f) {
  return Eigen::Vector3d(x.x() / f, x.y() / f, 1).normalized();
}

// Camera looking north, level: camera x east, y down, z north.
Eigen::Matrix3d level_north() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitY();
  r.col(1) = Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitX();
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Turns the solved sweep so that up is up (the camera's x axes of a sweep lie in the horizon's
// plane; its normal is the smallest eigenvector of their scatter) and the first frame looks at
// heading 0: for photos without attitude.
void level(std::vector<Eigen::Matrix3d>& rs, const std::vector<bool>& placed) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d down_sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t k = 0; k < rs.size(); ++k) {
    if (!placed[k]) continue;
    scatter += rs[k].col(0) * rs[k].col(0).transpose();
    down_sum += rs[k].col(1);
    ++n;
  }
  if (n < 3) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  // The x axes must spread over the horizon (a quarter turn or more) for the normal to be sure.
  if (eig.eigenvalues()[1] < 0.1 * n) return;
  Eigen::Vector3d up = eig.eigenvectors().col(0);
  if (up.dot(down_sum) > 0) up = -up;
  Eigen::Matrix3d q =
      Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d(0, 0, -1)).toRotationMatrix();
  std::size_t first = 0;
  while (!placed[first]) ++first;
  const Eigen::Vector3d axis = q * rs[first].col(2);
  const double heading = std::atan2(axis.y(), axis.x());
  q = Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()).toRotationMatrix() * q;
  for (auto& r : rs) r = q * r;
}

}  // namespace

StitchResult PhotosphereStitcher::stitch(const std::vector<SphereFrame>& frames,
                                         const Progress& progress) const {
  StitchResult result;
  auto report = [&](std::string_view stage, double fraction) {
    if (progress) progress(stage, fraction);
  };
  const int n = static_cast<int>(frames.size());
  if (n < 2) {
    result.error = "a photosphere needs at least 2 overlapping frames, got " + std::to_string(n);
    return result;
  }
  const cv::Size size = frames[0].bgr.size();
  for (int k = 0; k < n; ++k) {
    const auto& f = frames[static_cast<std::size_t>(k)].bgr;
    if (f.empty() || f.type() != CV_8UC3 || f.size() != size) {
      result.error = "frame " + std::to_string(k) +
                     " is empty, not 8-bit colour or not the size of the first (" +
                     std::to_string(size.width) + "x" + std::to_string(size.height) +
                     "): every frame of a sweep comes from the same camera";
      return result;
    }
  }
  const bool with_priors = std::all_of(
      frames.begin(), frames.end(), [](const SphereFrame& f) { return f.r_world_cam.has_value(); });
  // The camera: the given one at the frames' size, or a first guess refined below.
  const bool known_camera = options_.camera.has_value();
  image::CameraIntrinsics k =
      known_camera ? *options_.camera
                   : image::CameraIntrinsics::from_fov(size.width, size.height, 60.0);
  if (k.width != size.width || k.height != size.height) k = k.scaled_to(size.width, size.height);

  // 1. Features.
  const FeatureFinder finder(options_.features);
  std::vector<FrameFeatures> features(static_cast<std::size_t>(n));
  std::vector<std::vector<Eigen::Vector2d>> points(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    auto& ff = features[static_cast<std::size_t>(f)];
    ff = finder.find(frames[static_cast<std::size_t>(f)].bgr);
    auto& pts = points[static_cast<std::size_t>(f)];
    pts.reserve(ff.keypoints.size());
    for (const auto& kp : ff.keypoints) {
      const Eigen::Vector2d u = k.undistort_pixel(kp.pt.x, kp.pt.y);
      pts.emplace_back(u.x() - k.cx, u.y() - k.cy);
    }
    report("features", 0.25 * (f + 1) / n);
  }

  // 2. Which pairs to match: neighbours by the priors, or every pair.
  std::vector<std::pair<int, int>> candidates;
  // Neighbours up to half a frame apart: farther pairs overlap less and, the camera being
  // ahead of the axis it turns about, see more parallax than a rotation explains.
  const double max_axis_angle = 0.5 * k.hfov_deg() * kDeg;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (with_priors) {
        const Eigen::Vector3d ai = frames[static_cast<std::size_t>(i)].r_world_cam->col(2);
        const Eigen::Vector3d aj = frames[static_cast<std::size_t>(j)].r_world_cam->col(2);
        if (std::atan2(ai.cross(aj).norm(), ai.dot(aj)) > max_axis_angle) continue;
      }
      candidates.emplace_back(i, j);
    }
  }
  PairMatcher matcher(options_.ratio);
  matcher.index(features);
  std::vector<std::vector<std::pair<int, int>>> putative(candidates.size());
  std::vector<double> focals;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const auto [i, j] = candidates[c];
    putative[c] = matcher.match(features, i, j);
    if (!known_camera && putative[c].size() >= 30) {
      // Unknown camera: the focal length from the pair's homography (centred pixels).
      std::vector<cv::Point2f> a, b;
      for (const auto& [qi, tj] : putative[c]) {
        const auto& pa = points[static_cast<std::size_t>(i)][static_cast<std::size_t>(qi)];
        const auto& pb = points[static_cast<std::size_t>(j)][static_cast<std::size_t>(tj)];
        a.emplace_back(static_cast<float>(pa.x()), static_cast<float>(pa.y()));
        b.emplace_back(static_cast<float>(pb.x()), static_cast<float>(pb.y()));
      }
      std::vector<unsigned char> in;
      const cv::Mat h = cv::findHomography(a, b, cv::RANSAC, 3.0, in);
      if (!h.empty() && cv::countNonZero(in) >= options_.min_inliers) {
        double f0 = 0, f1 = 0;
        bool ok0 = false, ok1 = false;
        cv::detail::focalsFromHomography(h, f0, f1, ok0, ok1);
        if (ok0 && ok1) focals.push_back(std::sqrt(f0 * f1));
      }
    }
    report("matching",
           0.25 + 0.25 * static_cast<double>(c + 1) / static_cast<double>(candidates.size()));
  }
  double focal = k.fx;
  if (!known_camera && !focals.empty()) focal = median(focals);

  // 3. A rotation per pair, by RANSAC; a pair counts with enough inliers for its matches.
  std::vector<VerifiedPair> verified;
  const RotationRansac ransac(3.0 / focal);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const auto [i, j] = candidates[c];
    std::vector<RayPair> rays;
    rays.reserve(putative[c].size());
    for (const auto& [qi, tj] : putative[c]) {
      rays.push_back(
          {ray_of(points[static_cast<std::size_t>(i)][static_cast<std::size_t>(qi)], focal),
           ray_of(points[static_cast<std::size_t>(j)][static_cast<std::size_t>(tj)], focal)});
    }
    const auto r = ransac.estimate(rays);
    const auto inliers = static_cast<double>(r.inliers.size());
    if (!r.ok || static_cast<int>(r.inliers.size()) < options_.min_inliers ||
        inliers < 8 + 0.3 * static_cast<double>(rays.size())) {
      continue;
    }
    VerifiedPair vp{i, j, r.r, {}};
    // At most 200 inliers per pair, spread over the list, carry the adjustment.
    const std::size_t step = std::max<std::size_t>(1, r.inliers.size() / 200);
    for (std::size_t s = 0; s < r.inliers.size(); s += step) {
      const auto& m = putative[c][static_cast<std::size_t>(r.inliers[s])];
      vp.inliers.emplace_back(
          points[static_cast<std::size_t>(i)][static_cast<std::size_t>(m.first)],
          points[static_cast<std::size_t>(j)][static_cast<std::size_t>(m.second)]);
    }
    verified.push_back(std::move(vp));
  }
  result.pairs = static_cast<int>(verified.size());

  // 4. Initial rotations: the priors, or chained from the first frame along the best pairs.
  std::vector<Eigen::Matrix3d> rotations(static_cast<std::size_t>(n), Eigen::Matrix3d::Identity());
  std::vector<bool> placed(static_cast<std::size_t>(n), false);
  std::vector<std::vector<const VerifiedPair*>> edges(static_cast<std::size_t>(n));
  for (const auto& vp : verified) {
    edges[static_cast<std::size_t>(vp.i)].push_back(&vp);
    edges[static_cast<std::size_t>(vp.j)].push_back(&vp);
  }
  {
    // Placed: connected to the first frame (or to any frame with a prior) through verified
    // pairs; best pairs first (a maximum spanning tree, Prim).
    using Item = std::pair<std::size_t, std::pair<int, int>>;  // inliers, (from, to)
    std::priority_queue<Item> queue;
    auto place = [&](int f, const Eigen::Matrix3d& r) {
      placed[static_cast<std::size_t>(f)] = true;
      rotations[static_cast<std::size_t>(f)] = r;
      for (const auto* e : edges[static_cast<std::size_t>(f)]) {
        const int other = e->i == f ? e->j : e->i;
        if (!placed[static_cast<std::size_t>(other)]) queue.push({e->inliers.size(), {f, other}});
      }
    };
    place(0, with_priors ? *frames[0].r_world_cam : level_north());
    while (!queue.empty()) {
      const auto [count, link] = queue.top();
      queue.pop();
      const auto [from, to] = link;
      if (placed[static_cast<std::size_t>(to)]) continue;
      const VerifiedPair* e = nullptr;
      for (const auto* c : edges[static_cast<std::size_t>(from)]) {
        if ((c->i == from && c->j == to) || (c->i == to && c->j == from)) e = c;
      }
      const Eigen::Matrix3d rel = e->i == from ? e->r_ij : e->r_ij.transpose();
      place(to, with_priors ? *frames[static_cast<std::size_t>(to)].r_world_cam
                            : rotations[static_cast<std::size_t>(from)] * rel);
    }
  }
  report("adjusting", 0.55);

  // 5. Bundle adjustment over every verified pair between placed frames.
  std::vector<BundleMatch> matches;
  std::vector<int> match_pair;
  for (std::size_t p = 0; p < verified.size(); ++p) {
    const auto& vp = verified[p];
    if (!placed[static_cast<std::size_t>(vp.i)] || !placed[static_cast<std::size_t>(vp.j)])
      continue;
    for (const auto& [a, b] : vp.inliers) {
      matches.push_back({vp.i, vp.j, a, b});
      match_pair.push_back(static_cast<int>(p));
    }
  }
  std::vector<std::optional<Eigen::Matrix3d>> priors;
  if (with_priors) {
    for (const auto& f : frames) priors.push_back(f.r_world_cam);
  }
  BundleAdjuster::Options ba;
  // The focal length is refined even for a known camera: a camera ahead of the axis it turns
  // about also slides sideways, which moves the seabed across the picture a few percent more
  // than the turn alone (r / d: 0.25 m ahead, 4-5 m away); a longer focal length absorbs that.
  ba.refine_focal = true;
  ba.prior_sigma_rad = options_.prior_sigma_deg * kDeg;
  const auto adjusted = BundleAdjuster(ba).adjust(rotations, focal, priors, matches);
  result.rms_px = adjusted.final_rms_px;
  result.focal_px = focal;
  if (!with_priors) level(rotations, placed);
  report("adjusting", 0.65);

  // 6. What became of each frame, and whether the loop closed.
  const double hfov_scale = focal / k.fx;
  k.fx *= hfov_scale;
  k.fy *= hfov_scale;
  result.frames.resize(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    auto& s = result.frames[static_cast<std::size_t>(f)];
    const auto& r = rotations[static_cast<std::size_t>(f)];
    s.placed = placed[static_cast<std::size_t>(f)];
    s.heading_deg = EquirectProjection::heading(r.col(2)) / kDeg;
    s.elevation_deg = EquirectProjection::elevation(r.col(2)) / kDeg;
    if (with_priors) {
      s.prior_error_deg =
          BundleAdjuster::log(frames[static_cast<std::size_t>(f)].r_world_cam->transpose() * r)
              .norm() /
          kDeg;
    }
    s.matched_pairs = static_cast<int>(edges[static_cast<std::size_t>(f)].size());
  }
  {
    std::vector<bool> covered(360, false);
    const double half = k.hfov_deg() / 2;
    for (const auto& s : result.frames) {
      if (!s.placed) continue;
      for (int d = static_cast<int>(std::floor(s.heading_deg - half));
           d <= static_cast<int>(std::ceil(s.heading_deg + half)); ++d) {
        covered[static_cast<std::size_t>(((d % 360) + 360) % 360)] = true;
      }
    }
    result.coverage_deg = static_cast<double>(std::count(covered.begin(), covered.end(), true));
    double sq = 0;
    int count = 0;
    bool joined = false;
    for (std::size_t m = 0; m < matches.size(); ++m) {
      const auto& vp = verified[static_cast<std::size_t>(match_pair[m])];
      if ((vp.i == 0 && vp.j == n - 1) || (vp.i == n - 1 && vp.j == 0)) {
        joined = true;
        sq += adjusted.residual_px[m] * adjusted.residual_px[m];
        ++count;
      }
    }
    result.loop_rms_px = count ? std::sqrt(sq / count) : 0;
    result.loop_closed = joined && result.coverage_deg >= 359 && n >= 3;
  }
  const int placed_count = static_cast<int>(std::count(placed.begin(), placed.end(), true));
  if (placed_count < 2) {
    result.error = "no two frames overlap enough to be matched (" + std::to_string(result.pairs) +
                   " verified pairs): take the photos closer together, about a third of a "
                   "frame's width apart, over textured ground";
    return result;
  }

  // 7. Warp, compensate the exposure, blend.
  int width = static_cast<int>(std::lround(2 * std::numbers::pi * focal / 2)) * 2;
  width = std::clamp(width, 16, options_.max_width - options_.max_width % 2);
  const EquirectProjection projection(width);
  const SphereWarper warper(projection);
  std::vector<WarpedFrame> warped(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    if (placed[static_cast<std::size_t>(f)]) {
      warped[static_cast<std::size_t>(f)] = warper.warp(frames[static_cast<std::size_t>(f)].bgr, k,
                                                        rotations[static_cast<std::size_t>(f)]);
    }
    report("warping", 0.65 + 0.15 * (f + 1) / n);
  }
  std::vector<std::pair<int, int>> overlapping;
  for (const auto& vp : verified) {
    if (placed[static_cast<std::size_t>(vp.i)] && placed[static_cast<std::size_t>(vp.j)]) {
      overlapping.emplace_back(vp.i, vp.j);
    }
  }
  const auto gains = ExposureGains().solve(n, SphereBlender::overlaps(warped, overlapping, width));
  for (int f = 0; f < n; ++f) {
    result.frames[static_cast<std::size_t>(f)].gain = gains[static_cast<std::size_t>(f)];
  }
  report("blending", 0.85);
  result.pano = SphereBlender(options_.bands).blend(warped, gains, width);
  report("done", 1.0);
  result.ok = true;
  return result;
}

}  // namespace scorpion::vehicle::photosphere
