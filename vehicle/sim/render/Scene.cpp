#include "vehicle/sim/render/Scene.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

namespace scorpion::vehicle::sim::render {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

void require(bool ok, int id, const std::string& what) {
  if (!ok) throw std::invalid_argument("scene object " + std::to_string(id) + ": " + what);
}
void require_albedo(const Albedo& a, int id, const char* field) {
  for (const double c : a) {
    require(c >= 0 && c <= 1, id, std::string(field) + " channels must be within 0..1");
  }
}
void require_cls(const std::string& cls, int id) {
  // camera::GroundTruthObject carries the class in 24 chars including the terminator.
  require(!cls.empty() && cls.size() < 24, id, "cls must be 1..23 characters, got '" + cls + "'");
}

// A plain square or circle marker of the default plate size, as the default scene lays them.
Marker plain_marker(int id, const char* cls, MarkerShape shape, const Eigen::Vector2d& centre_ne,
                    double yaw_rad, const Albedo& colour) {
  Marker m;
  m.id = id;
  m.cls = cls;
  m.centre_ne = centre_ne;
  m.yaw_rad = yaw_rad;
  m.shape = shape;
  m.size_m = 0.3;
  m.colour = colour;
  return m;
}
}  // namespace

Scene Scene::default_scene() {
  Scene s;
  s.seabed_depth_m = 5.0;
  s.seabed_seed = 1;

  Marker t;
  t.id = 1;
  t.cls = "marker_red_T";
  t.centre_ne = {3.5, 0.0};
  t.yaw_rad = 0;
  t.shape = MarkerShape::kT;
  t.size_m = 0.5;
  t.colour = {0.04, 0.05, 0.80};      // red T
  t.background = {0.05, 0.70, 0.85};  // on a yellow plate
  s.objects.emplace_back(t);
  s.objects.emplace_back(plain_marker(2, "marker_blue_square", MarkerShape::kSquare, {2.9, 1.3},
                                      20 * kDeg, {0.75, 0.25, 0.04}));
  s.objects.emplace_back(plain_marker(3, "marker_yellow_circle", MarkerShape::kCircle, {2.8, -1.4},
                                      0, {0.05, 0.70, 0.85}));
  s.objects.emplace_back(plain_marker(4, "marker_red_circle", MarkerShape::kCircle, {6.3, -0.5}, 0,
                                      {0.04, 0.05, 0.80}));

  Pipe pipe;
  pipe.id = 5;
  pipe.centre_ne = {4.3, -1.1};
  pipe.yaw_rad = 35 * kDeg;
  pipe.length_m = 1.0;
  pipe.outer_diameter_m = 0.040;
  s.objects.emplace_back(pipe);

  CrackedPanel panel;
  panel.id = 6;
  panel.centre_ne = {5.4, 1.2};
  panel.yaw_rad = -15 * kDeg;
  panel.length_m = 1.0;
  panel.width_m = 0.6;
  // One long crack across the slab with a branch, and a short hairline near a corner.
  panel.cracks.push_back(
      {{{-0.45, -0.12}, {-0.25, -0.05}, {-0.08, -0.09}, {0.10, 0.04}, {0.28, 0.02}, {0.44, 0.16}},
       0.012});
  panel.cracks.push_back({{{0.10, 0.04}, {0.14, 0.15}, {0.09, 0.27}}, 0.008});
  panel.cracks.push_back({{{-0.38, 0.20}, {-0.30, 0.24}, {-0.22, 0.22}}, 0.006});
  s.objects.emplace_back(panel);

  Bottle lying;
  lying.id = 7;
  lying.centre_ne = {3.3, 0.85};
  lying.yaw_rad = 70 * kDeg;
  s.objects.emplace_back(lying);

  Bottle standing;
  standing.id = 8;
  standing.centre_ne = {6.6, 1.9};
  standing.upright = true;
  standing.colour = {0.06, 0.22, 0.45};  // brown glass
  s.objects.emplace_back(standing);

  Jellyfish near;
  near.id = 9;
  near.centre_ned = {4.2, 0.5, 3.7};
  near.bell_diameter_m = 0.26;
  near.phase_rad = 0.0;
  s.objects.emplace_back(near);

  Jellyfish far;
  far.id = 10;
  far.centre_ned = {7.5, -1.6, 3.4};
  far.bell_diameter_m = 0.22;
  far.pulse_period_s = 2.1;
  far.phase_rad = 1.9;
  s.objects.emplace_back(far);
  return s;
}

std::map<std::string, double> Scene::known_sizes() const {
  std::map<std::string, double> sizes;
  std::set<std::string> mixed;
  for (const auto& object : objects) {
    const auto* m = std::get_if<Marker>(&object);
    if (m == nullptr) continue;
    const auto [it, added] = sizes.emplace(m->cls, m->size_m);
    if (!added && it->second != m->size_m) mixed.insert(m->cls);
  }
  for (const auto& cls : mixed) sizes.erase(cls);
  return sizes;
}

std::set<std::string> Scene::classes() const {
  std::set<std::string> out;
  for (const auto& object : objects) {
    std::visit([&](const auto& o) { out.insert(o.cls); }, object);
  }
  return out;
}

void Scene::validate() const {
  if (!(seabed_depth_m > 0.2 && seabed_depth_m <= 200)) {
    throw std::invalid_argument("scene.seabed_depth_m " + std::to_string(seabed_depth_m) +
                                " is outside (0.2, 200] m");
  }
  water.validate();
  std::set<int> ids;
  for (const auto& object : objects) {
    std::visit(
        [&](const auto& o) {
          require(ids.insert(o.id).second, o.id, "id is used twice");
          require_cls(o.cls, o.id);
          if constexpr (requires { o.centre_ne; }) {
            require(o.centre_ne.allFinite(), o.id, "centre_ne must be finite");
            require(std::isfinite(o.yaw_rad), o.id, "yaw_rad must be finite");
          }
        },
        object);
    if (const auto* m = std::get_if<Marker>(&object)) {
      require(m->size_m > 0.01 && m->size_m < 10, m->id, "size_m must be within 0.01..10 m");
      require_albedo(m->colour, m->id, "colour");
      require_albedo(m->background, m->id, "background");
    } else if (const auto* p = std::get_if<CrackedPanel>(&object)) {
      require(p->length_m > 0.05 && p->length_m < 20 && p->width_m > 0.05 && p->width_m < 20, p->id,
              "length_m and width_m must be within 0.05..20 m");
      require(p->thickness_m >= 0 && p->thickness_m < 1, p->id, "thickness_m must be 0..1 m");
      require_albedo(p->concrete, p->id, "concrete");
      for (const auto& c : p->cracks) {
        require(c.points_m.size() >= 2, p->id, "a crack needs at least two points");
        require(c.width_m > 0 && c.width_m < 0.2, p->id, "crack width_m must be within 0..0.2 m");
      }
    } else if (const auto* q = std::get_if<Pipe>(&object)) {
      require(q->length_m > 0.05 && q->length_m < 20, q->id, "length_m must be 0.05..20 m");
      require(q->outer_diameter_m > 0.005 && q->outer_diameter_m < 1, q->id,
              "outer_diameter_m must be 0.005..1 m");
      require_albedo(q->colour, q->id, "colour");
    } else if (const auto* b = std::get_if<Bottle>(&object)) {
      require(b->length_m > 0.05 && b->length_m < 2 && b->diameter_m > 0.01 &&
                  b->diameter_m < b->length_m,
              b->id, "length_m must be 0.05..2 m and diameter_m 0.01..length_m");
      require(b->opacity > 0 && b->opacity <= 1, b->id, "opacity must be within (0, 1]");
      require_albedo(b->colour, b->id, "colour");
    } else if (const auto* c = std::get_if<Chessboard>(&object)) {
      require(c->squares_x >= 3 && c->squares_x <= 40 && c->squares_y >= 3 && c->squares_y <= 40,
              c->id, "squares_x and squares_y must be 3..40");
      require(c->square_m >= 0.005 && c->square_m <= 0.5, c->id, "square_m must be 0.005..0.5 m");
      require(c->margin_m >= 0 && c->margin_m <= 0.5, c->id, "margin_m must be 0..0.5 m");
      require_albedo(c->black, c->id, "black");
      require_albedo(c->white, c->id, "white");
    } else if (const auto* j = std::get_if<Jellyfish>(&object)) {
      require(j->bell_diameter_m > 0.02 && j->bell_diameter_m < 2, j->id,
              "bell_diameter_m must be 0.02..2 m");
      require(j->pulse_period_s > 0.2, j->id, "pulse_period_s must be above 0.2 s");
      require(j->drift_amplitude_m >= 0 && j->drift_amplitude_m < 5, j->id,
              "drift_amplitude_m must be 0..5 m");
      require(
          j->centre_ned.allFinite() && j->centre_ned.z() > 0 && j->centre_ned.z() < seabed_depth_m,
          j->id, "centre_ned must be finite and between the surface and the seabed");
      require_albedo(j->colour, j->id, "colour");
    }
  }
}

}  // namespace scorpion::vehicle::sim::render
