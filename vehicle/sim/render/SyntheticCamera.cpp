#include "vehicle/sim/render/SyntheticCamera.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>

#include "vehicle/sim/render/JellyfishState.hpp"
#include "vehicle/sim/render/ObjectOutline.hpp"
#include "vehicle/sim/render/ObjectPainter.hpp"

namespace scorpion::vehicle::sim::render {
namespace {
constexpr int kToneSteps = 16384;
constexpr float kInf = std::numeric_limits<float>::infinity();
// Light just under the surface seen through Snell's window (sky) relative to the daylight.
constexpr double kSkyRadiance = 1.6;
// cos(48.6 deg): rays steeper than this towards the surface see the sky, the rest see the
// surface's total internal reflection of the water below.
constexpr double kSnellWindowCos = 0.661;
// Objects are listed while their direct signal keeps at least this fraction: beyond that
// range they are lost in the water (a pilot could not point at them either).
constexpr double kListedTransmission = 0.05;

Eigen::Matrix3d yaw_axes(double yaw) {
  Eigen::Matrix3d a;
  a << std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1;
  return a;
}
}  // namespace

SyntheticCamera::SyntheticCamera(std::shared_ptr<const PreparedScene> scene,
                                 const image::CameraIntrinsics& k, CameraMount mount)
    : scene_(std::move(scene)), k_(k), mount_(std::move(mount)) {
  if (!scene_) throw std::invalid_argument("SyntheticCamera '" + mount_.name + "': no scene given");
  if (k_.width < 16 || k_.height < 16 || !(k_.fx > 0) || !(k_.fy > 0)) {
    throw std::invalid_argument("SyntheticCamera '" + mount_.name +
                                "': intrinsics need a size of at least 16x16 and positive focal "
                                "lengths (use image::CameraIntrinsics::from_fov)");
  }
  const auto n = static_cast<std::size_t>(k_.width) * k_.height;
  ray_xy_.resize(n * 2);
  ray_norm_.resize(n);
  pixel_scale_.resize(n);
  vignette_.resize(n);
  colour_.resize(n * 3);
  depth_.resize(n);
  // Every pixel's ray through the lens, once: the renderer casts these, so the image is the
  // distorted one a real camera gives, with no resampling.
  for (int v = 0; v < k_.height; ++v) {
    for (int u = 0; u < k_.width; ++u) {
      const Eigen::Vector2d p = k_.undistort({(u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy});
      const auto i = static_cast<std::size_t>(v) * k_.width + u;
      ray_xy_[i * 2] = static_cast<float>(p.x());
      ray_xy_[i * 2 + 1] = static_cast<float>(p.y());
      // How much wider than a pinhole pixel this pixel's footprint is (the barrel spreads the
      // edges): the ideal step to the next pixel across, in pinhole pixels.
      const Eigen::Vector2d q = k_.undistort({(u + 1 - k_.cx) / k_.fx, (v + 1 - k_.cy) / k_.fy});
      pixel_scale_[i] = static_cast<float>(
          std::max(std::abs(q.x() - p.x()) * k_.fx, std::abs(q.y() - p.y()) * k_.fy));
      const double norm = std::sqrt(p.x() * p.x() + p.y() * p.y() + 1);
      ray_norm_[i] = static_cast<float>(norm);
      // Natural falloff of a small lens behind a flat port, softened: cos^4 at a third.
      const double c = 1 / norm;
      vignette_[i] = static_cast<float>(1 - 0.35 * (1 - c * c * c * c));
    }
  }
  tone_.resize(kToneSteps + 1);
  for (int i = 0; i <= kToneSteps; ++i) {
    const double x = static_cast<double>(i) / kToneSteps;
    // sRGB transfer curve: the camera's output is gamma encoded like any webcam's.
    const double y = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
    tone_[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(y * 255));
  }
  instances_.reserve(scene_->scene().objects.size());
  points_.reserve(scene_->scene().objects.size() * 160);
  frame_.k = &k_;
  frame_.ray_xy = ray_xy_.data();
  frame_.ray_norm = ray_norm_.data();
  frame_.colour = colour_.data();
  frame_.depth = depth_.data();
  frame_.water = &scene_->water();
  frame_.ranges = &scene_->ranges();
}

std::unique_ptr<SyntheticCamera> SyntheticCamera::front(std::shared_ptr<const PreparedScene> scene,
                                                        int width, int height) {
  return std::make_unique<SyntheticCamera>(std::move(scene), front_camera_intrinsics(width, height),
                                           CameraMount::front());
}

std::unique_ptr<SyntheticCamera> SyntheticCamera::wide(std::shared_ptr<const PreparedScene> scene,
                                                       int width, int height) {
  return std::make_unique<SyntheticCamera>(std::move(scene), wide_camera_intrinsics(width, height),
                                           CameraMount::wide());
}

std::unique_ptr<SyntheticCamera> SyntheticCamera::down(std::shared_ptr<const PreparedScene> scene,
                                                       int width, int height) {
  return std::make_unique<SyntheticCamera>(std::move(scene), down_camera_intrinsics(width, height),
                                           CameraMount::down());
}

void SyntheticCamera::render(const sim::TruthPose& vehicle, double t_s, cv::Mat& bgr,
                             std::vector<camera::GroundTruthObject>& objects) {
  objects.clear();
  if (bgr.rows != k_.height || bgr.cols != k_.width || bgr.type() != CV_8UC3) {
    bgr.create(k_.height, k_.width, CV_8UC3);
  }
  const double seabed = scene_->scene().seabed_depth_m;
  const std::optional<CameraPose> pose = mount_.camera_pose(vehicle);
  if (!pose || pose->position_ned.z() >= seabed - 0.01) {
    const double depth =
        pose ? std::clamp(pose->position_ned.z(), 0.0, seabed) : std::clamp(seabed / 2, 0.0, 5.0);
    render_water_only(pose.value_or(CameraPose{}), depth);
    set_white_balance();
    tone_map(bgr);
    return;
  }
  const double cam_depth = std::max(0.0, pose->position_ned.z());
  frame_.pose = *pose;
  // Auto exposure: the water around the camera keeps about the same brightness at any depth.
  frame_.exposure = 0.9 / scene_->water().ambient(cam_depth)[1];
  const Rgb3 veil = scene_->water().veiling_light(cam_depth);
  for (int c = 0; c < 3; ++c) frame_.veil[c] = static_cast<float>(veil[c] * frame_.exposure);

  render_seabed_and_water();
  // White balance from the seabed and the water alone: the few objects would barely move it,
  // and leaving them out keeps an object's pixels the only ones that change when it moves.
  set_white_balance();
  place_objects(t_s);
  paint_objects(t_s);
  tone_map(bgr);
  list_objects(objects);
}

void SyntheticCamera::set_white_balance() {
  // Like a camera's grey-world auto white balance, but only most of the way (a real one cannot make
  // the water grey either): the means of every 8th pixel on every 8th row, gains to the power 0.65.
  double sum[3] = {0, 0, 0};
  for (int v = 4; v < k_.height; v += 8) {
    for (int u = 4; u < k_.width; u += 8) {
      const float* c = &colour_[(static_cast<std::size_t>(v) * k_.width + u) * 3];
      for (int ch = 0; ch < 3; ++ch) sum[ch] += static_cast<double>(c[ch]);
    }
  }
  for (int c = 0; c < 3; ++c) {
    const double ratio = sum[1] > 0 && sum[c] > 0 ? sum[1] / sum[c] : 1.0;
    white_balance_[c] = static_cast<float>(std::clamp(std::pow(ratio, 0.65), 0.5, 4.0));
  }
}

void SyntheticCamera::render_water_only(const CameraPose& pose, double depth_m) {
  const double exposure = 0.9 / scene_->water().ambient(depth_m)[1];
  const Rgb3 veil = scene_->water().veiling_light(depth_m);
  frame_.pose = pose;
  for (int v = 0; v < k_.height; ++v) {
    for (int u = 0; u < k_.width; ++u) {
      const auto i = static_cast<std::size_t>(v) * k_.width + u;
      const double up =
          -frame_.direction(static_cast<int>(i)).z() / static_cast<double>(ray_norm_[i]);
      const double f = FrameTarget::veil_factor(up);
      for (int c = 0; c < 3; ++c) colour_[i * 3 + c] = static_cast<float>(veil[c] * exposure * f);
      depth_[i] = kInf;
    }
  }
}

void SyntheticCamera::render_seabed_and_water() {
  const Scene& scene = scene_->scene();
  const SeabedTexture& tex = scene_->seabed();
  const RangeTable& ranges = scene_->ranges();
  const Eigen::Vector3d c = frame_.pose.position_ned;
  const double h = scene.seabed_depth_m - c.z();  // > 0 here
  const double cam_depth = std::max(0.0, c.z());
  const double max_range = ranges.max_range_m();
  const Rgb3 e = scene_->water().ambient(scene.seabed_depth_m);
  float light[3];
  for (int ch = 0; ch < 3; ++ch) light[ch] = static_cast<float>(e[ch] * frame_.exposure);
  const float sky = static_cast<float>(kSkyRadiance * scene.water.surface_light * frame_.exposure);
  const double inv_fx = 1.0 / k_.fx;
  const int w = k_.width;
  for (int v = 0; v < k_.height; ++v) {
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      const Eigen::Vector3d d = frame_.direction(i);
      const auto nrm = static_cast<double>(ray_norm_[static_cast<std::size_t>(i)]);
      const double inv_nrm = 1.0 / nrm;
      const float veil_scale = FrameTarget::veil_factor(-d.z() * inv_nrm);
      float* out = &colour_[static_cast<std::size_t>(i) * 3];
      if (d.z() > 1e-9) {
        const double inv_dz = 1.0 / d.z();
        const double t = h * inv_dz;
        const double range = t * nrm;
        if (range < max_range) {
          float albedo[3];
          // Seabed distance between neighbouring pixels: range over fx, stretched by the slant.
          const double footprint = t * nrm * nrm * inv_dz * inv_fx *
                                   static_cast<double>(pixel_scale_[static_cast<std::size_t>(i)]);
          if (scene.bare_seabed) {
            for (int ch = 0; ch < 3; ++ch) albedo[ch] = scene.bare_albedo[ch];
          } else {
            tex.sample(c.x() + t * d.x(), c.y() + t * d.y(), footprint, albedo);
          }
          const int r = ranges.index(range);
          const float* tr = ranges.transmission(r);
          const float* bs = ranges.backscatter(r);
          for (int ch = 0; ch < 3; ++ch) {
            out[ch] = albedo[ch] * light[ch] * tr[ch] + frame_.veil[ch] * veil_scale * bs[ch];
          }
          depth_[static_cast<std::size_t>(i)] = static_cast<float>(range);
          continue;
        }
      } else if (d.z() < -1e-9) {
        // The underside of the surface: Snell's window, or the reflection of the deep water.
        const double range = cam_depth / -d.z() * nrm;
        const double up = -d.z() / nrm;
        const int r = ranges.index(range);
        const float* tr = ranges.transmission(r);
        const float* bs = ranges.backscatter(r);
        // The window's rim is softened over a few degrees, as small waves blur it.
        const double in_window = std::clamp((up - kSnellWindowCos) / 0.08 + 0.5, 0.0, 1.0);
        const double sky_j =
            static_cast<double>(sky) *
            (0.6 + 0.4 * std::max(0.0, up - kSnellWindowCos) / (1 - kSnellWindowCos));
        for (int ch = 0; ch < 3; ++ch) {
          const auto j = static_cast<float>(
              in_window * sky_j + (1 - in_window) * 0.6 * static_cast<double>(frame_.veil[ch]));
          out[ch] = j * tr[ch] + frame_.veil[ch] * veil_scale * bs[ch];
        }
        depth_[static_cast<std::size_t>(i)] = kInf;
        continue;
      }
      for (int ch = 0; ch < 3; ++ch) out[ch] = frame_.veil[ch] * veil_scale;
      depth_[static_cast<std::size_t>(i)] = kInf;
    }
  }
}

void SyntheticCamera::place_objects(double t_s) {
  instances_.clear();
  points_.clear();
  const Scene& scene = scene_->scene();
  const double seabed = scene.seabed_depth_m;
  for (std::size_t idx = 0; idx < scene.objects.size(); ++idx) {
    Instance in;
    in.index = idx;
    OrientedBox& b = in.box;
    const auto& object = scene.objects[idx];
    if (const auto* m = std::get_if<Marker>(&object)) {
      b.centre = {m->centre_ne.x(), m->centre_ne.y(), seabed - 0.002};
      b.axes = yaw_axes(m->yaw_rad);
      b.half = {m->size_m / 2, m->size_m / 2, 0.001};
    } else if (const auto* c = std::get_if<Chessboard>(&object)) {
      b.centre = {c->centre_ne.x(), c->centre_ne.y(), seabed - 0.002};
      b.axes = yaw_axes(c->yaw_rad);
      b.half = {c->length_m() / 2, c->width_m() / 2, 0.001};
    } else if (const auto* p = std::get_if<CrackedPanel>(&object)) {
      b.centre = {p->centre_ne.x(), p->centre_ne.y(), seabed - p->thickness_m / 2};
      b.axes = yaw_axes(p->yaw_rad);
      b.half = {p->length_m / 2, p->width_m / 2, std::max(0.001, p->thickness_m / 2)};
    } else if (const auto* q = std::get_if<Pipe>(&object)) {
      const double r = q->outer_diameter_m / 2;
      b.centre = {q->centre_ne.x(), q->centre_ne.y(), seabed - r};
      b.axes = yaw_axes(q->yaw_rad);
      b.half = {q->length_m / 2, r, r};
    } else if (const auto* bo = std::get_if<Bottle>(&object)) {
      const double r = bo->diameter_m / 2;
      if (bo->upright) {
        // Local x points up; y along the yaw; z completes a right-handed frame.
        b.axes.col(0) = Eigen::Vector3d(0, 0, -1);
        b.axes.col(1) = Eigen::Vector3d(std::cos(bo->yaw_rad), std::sin(bo->yaw_rad), 0);
        b.axes.col(2) = b.axes.col(0).cross(b.axes.col(1));
        b.centre = {bo->centre_ne.x(), bo->centre_ne.y(), seabed - bo->length_m / 2};
      } else {
        b.axes = yaw_axes(bo->yaw_rad);
        b.centre = {bo->centre_ne.x(), bo->centre_ne.y(), seabed - r};
      }
      b.half = {bo->length_m / 2, r, r};
    } else if (const auto* j = std::get_if<Jellyfish>(&object)) {
      const JellyfishState s = JellyfishState::at(*j, t_s);
      const double arms = s.arms_length_m();
      b.centre = s.rim_centre_ned + Eigen::Vector3d(0, 0, (arms - s.bell_height_m) / 2);
      b.axes = Eigen::Matrix3d::Identity();
      b.half = {s.bell_radius_m, s.bell_radius_m, (arms + s.bell_height_m) / 2};
    }
    in.distance_m = (b.centre - frame_.pose.position_ned).norm();
    if (in.distance_m - b.half.norm() > scene_->ranges().max_range_m()) continue;
    std::optional<ScreenRect> rect = b.project(k_, frame_.pose);
    if (!rect) continue;
    // Tighter: the outline's projection, when all of it is in front of the camera.
    in.first_point = points_.size();
    ObjectOutline::append(object, b, t_s, points_);
    in.point_count = points_.size() - in.first_point;
    ScreenRect tight{
        std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    bool all_in_front = in.point_count > 0;
    for (std::size_t p = in.first_point; p < points_.size() && all_in_front; ++p) {
      const Eigen::Vector3d q = frame_.pose.to_camera(points_[p]);
      if (q.z() < 0.02) {
        all_in_front = false;
        break;
      }
      const Eigen::Vector2d px = *k_.project(q);
      const double x = px.x(), y = px.y();
      tight = {std::min(tight.x0, x), std::min(tight.y0, y), std::max(tight.x1, x),
               std::max(tight.y1, y)};
    }
    if (all_in_front) rect = tight;
    in.rect = rect->clipped(k_.width, k_.height);
    if (in.rect.empty()) continue;
    instances_.push_back(in);
  }
}

void SyntheticCamera::paint_objects(double t_s) {
  const Scene& scene = scene_->scene();
  const double seabed = scene.seabed_depth_m;
  // Flat things first (they lie on the seabed), then solids (depth tested), then the
  // translucent jellyfish far to near.
  for (const Instance& in : instances_) {
    const auto& object = scene.objects[in.index];
    const DecalTexture* decal = scene_->decal(in.index);
    if (const auto* m = std::get_if<Marker>(&object)) {
      ObjectPainter::decal(frame_, *decal, m->centre_ne, m->yaw_rad, seabed - 0.002, in.rect);
    } else if (const auto* c = std::get_if<Chessboard>(&object)) {
      ObjectPainter::decal(frame_, *decal, c->centre_ne, c->yaw_rad, seabed - 0.002, in.rect);
    } else if (const auto* p = std::get_if<CrackedPanel>(&object)) {
      ObjectPainter::decal(frame_, *decal, p->centre_ne, p->yaw_rad, seabed - p->thickness_m,
                           in.rect);
    }
  }
  for (const Instance& in : instances_) {
    const auto& object = scene.objects[in.index];
    if (const auto* q = std::get_if<Pipe>(&object)) {
      const CylinderPart part{-q->length_m / 2, q->length_m / 2, q->outer_diameter_m / 2};
      ObjectPainter::solid(frame_, in.box, {&part, 1}, SolidLook{q->colour, 1.0f, 0.25, true},
                           in.rect);
    } else if (const auto* b = std::get_if<Bottle>(&object)) {
      const double l = b->length_m, r = b->diameter_m / 2;
      const CylinderPart parts[] = {{-l / 2, l / 2 - 0.32 * l, r},
                                    {l / 2 - 0.32 * l, l / 2 - 0.22 * l, 0.62 * r},
                                    {l / 2 - 0.22 * l, l / 2, 0.34 * r}};
      ObjectPainter::solid(frame_, in.box, parts,
                           SolidLook{b->colour, static_cast<float>(b->opacity), 0.9, false},
                           in.rect);
    }
  }
  // Far to near, so nearer translucent layers go over farther ones.
  std::sort(instances_.begin(), instances_.end(),
            [](const Instance& a, const Instance& b) { return a.distance_m > b.distance_m; });
  for (const Instance& in : instances_) {
    if (const auto* j = std::get_if<Jellyfish>(&scene.objects[in.index])) {
      ObjectPainter::jellyfish(frame_, *j, JellyfishState::at(*j, t_s), t_s, in.rect);
    }
  }
}

void SyntheticCamera::list_objects(std::vector<camera::GroundTruthObject>& objects) const {
  const Scene& scene = scene_->scene();
  const double listed_range = scene_->water().range_for_transmission(kListedTransmission);
  for (const Instance& in : instances_) {
    if (in.distance_m > listed_range) continue;
    int inside = 0;
    for (std::size_t p = in.first_point; p < in.first_point + in.point_count; ++p) {
      const Eigen::Vector3d q = frame_.pose.to_camera(points_[p]);
      if (q.z() < 0.02) continue;
      const Eigen::Vector2d px = *k_.project(q);
      const double x = px.x(), y = px.y();
      if (x >= 0 && y >= 0 && x < k_.width && y < k_.height) ++inside;
    }
    const double fraction = in.point_count > 0
                                ? static_cast<double>(inside) / static_cast<double>(in.point_count)
                                : in.box.visible_fraction(k_, frame_.pose);
    if (fraction <= 0) continue;
    camera::GroundTruthObject g;
    const auto& object = scene.objects[in.index];
    std::visit(
        [&](const auto& o) {
          g.id = o.id;
          std::strncpy(g.cls.data(), o.cls.c_str(), g.cls.size() - 1);
        },
        object);
    g.bbox_px = {static_cast<float>(in.rect.x0), static_cast<float>(in.rect.y0),
                 static_cast<float>(in.rect.x1), static_cast<float>(in.rect.y1)};
    g.distance_m = static_cast<float>(in.distance_m);
    g.visible_fraction = static_cast<float>(fraction);
    if (const auto* p = std::get_if<Pipe>(&object)) {
      const Eigen::Vector3d half_axis = in.box.axes.col(0) * (p->length_m / 2);
      const auto a = k_.project(frame_.pose.to_camera(in.box.centre - half_axis));
      const auto b = k_.project(frame_.pose.to_camera(in.box.centre + half_axis));
      if (a && b) {
        g.endpoints_px = {static_cast<float>(a->x()), static_cast<float>(a->y()),
                          static_cast<float>(b->x()), static_cast<float>(b->y())};
        g.has_endpoints = true;
      }
    }
    if (std::holds_alternative<Marker>(object)) {
      const double local[5][2] = {{0, 0}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
      int n = 0;
      for (const auto& l : local) {
        const Eigen::Vector3d w =
            in.box.centre +
            in.box.axes * Eigen::Vector3d(l[0] * in.box.half.x(), l[1] * in.box.half.y(), 0.0);
        const Eigen::Vector3d q = frame_.pose.to_camera(w);
        const auto px = q.z() > 0.02 ? k_.project(q) : std::nullopt;
        if (!px) break;
        g.keypoints_px[n++] = {static_cast<float>(px->x()), static_cast<float>(px->y())};
      }
      g.keypoint_count = n == 5 ? 5 : 0;
    }
    objects.push_back(g);
  }
  std::sort(objects.begin(), objects.end(),
            [](const camera::GroundTruthObject& a, const camera::GroundTruthObject& b) {
              return a.id < b.id;
            });
}

void SyntheticCamera::tone_map(cv::Mat& bgr) const {
  for (int v = 0; v < k_.height; ++v) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(v);
    const std::size_t base = static_cast<std::size_t>(v) * k_.width;
    for (int u = 0; u < k_.width; ++u) {
      const float g = vignette_[base + u] * static_cast<float>(kToneSteps);
      const float* c = &colour_[(base + u) * 3];
      for (int ch = 0; ch < 3; ++ch) {
        const float x = c[ch] * g * white_balance_[ch];
        const int idx = x >= static_cast<float>(kToneSteps) ? kToneSteps
                        : x > 0                             ? static_cast<int>(x)
                                                            : 0;
        row[u * 3 + ch] = tone_[static_cast<std::size_t>(idx)];
      }
    }
  }
}

}  // namespace scorpion::vehicle::sim::render
