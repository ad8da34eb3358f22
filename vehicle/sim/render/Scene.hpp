#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "vehicle/sim/render/WaterModel.hpp"

namespace scorpion::vehicle::sim::render {

// Albedo in linear light, [0] blue, [1] green, [2] red, each 0..1.
using Albedo = Rgb3;

// Positions are world NED: north, east in metres; things on the seabed lie on the flat seabed
// plane at Scene::seabed_depth_m. Yaw turns an object's local x from north towards east.

enum class MarkerShape { kT, kSquare, kCircle };

// A flat colour marker on the seabed. The T is drawn in `colour` on a square plate of
// `background` (size_m is the plate's side); squares and circles are plain (size_m: side or
// diameter). The T's bar is at the local +x end.
struct Marker {
  int id = 0;
  std::string cls;
  Eigen::Vector2d centre_ne = Eigen::Vector2d::Zero();
  double yaw_rad = 0;
  MarkerShape shape = MarkerShape::kSquare;
  double size_m = 0.3;
  Albedo colour{0.05, 0.05, 0.8};
  Albedo background{0.05, 0.75, 0.85};
};

// A crack drawn on a panel: a polyline in panel-local metres (x along the length, y along the
// width, origin at the centre) with a constant width.
struct Crack {
  std::vector<Eigen::Vector2d> points_m;
  double width_m = 0.01;
};

// A concrete-like slab lying on the seabed with cracks of known geometry.
struct CrackedPanel {
  int id = 0;
  std::string cls = "cracked_panel";
  Eigen::Vector2d centre_ne = Eigen::Vector2d::Zero();
  double yaw_rad = 0;
  double length_m = 1.0;
  double width_m = 0.6;
  double thickness_m = 0.04;
  Albedo concrete{0.50, 0.54, 0.56};
  std::vector<Crack> cracks;
};

// A straight PVC pipe lying on the seabed; its axis endpoints are ground truth for the length
// measurement tools.
struct Pipe {
  int id = 0;
  std::string cls = "pipe";
  Eigen::Vector2d centre_ne = Eigen::Vector2d::Zero();
  double yaw_rad = 0;
  double length_m = 1.0;
  double outer_diameter_m = 0.040;
  Albedo colour{0.78, 0.80, 0.80};
};

// A glass bottle, lying on the seabed or standing upright.
struct Bottle {
  int id = 0;
  std::string cls = "bottle";
  Eigen::Vector2d centre_ne = Eigen::Vector2d::Zero();
  double yaw_rad = 0;
  bool upright = false;
  double length_m = 0.25;
  double diameter_m = 0.07;
  Albedo colour{0.10, 0.45, 0.12};
  double opacity = 0.8;
};

// A moon jellyfish drifting in mid-water: its bell pulses and its centre wanders about
// centre_ned with the time the renderer is given.
struct Jellyfish {
  int id = 0;
  std::string cls = "jellyfish";
  Eigen::Vector3d centre_ned = Eigen::Vector3d::Zero();
  double bell_diameter_m = 0.25;
  double drift_amplitude_m = 0.25;
  double pulse_period_s = 1.8;
  double phase_rad = 0;
  Albedo colour{0.85, 0.78, 0.82};
};

// A printed calibration chessboard lying flat on the seabed: squares_x by squares_y squares of
// square_m (inner corners: one fewer each way), black and white, on a white margin. Local x
// runs along squares_x; the square at local (-x, -y) is black. Its inner corners are the
// truth a calibration is judged against.
struct Chessboard {
  int id = 0;
  std::string cls = "chessboard";
  Eigen::Vector2d centre_ne = Eigen::Vector2d::Zero();
  double yaw_rad = 0;
  int squares_x = 10;
  int squares_y = 7;
  double square_m = 0.025;
  double margin_m = 0.02;
  Albedo black{0.04, 0.04, 0.04};
  Albedo white{0.85, 0.85, 0.85};

  [[nodiscard]] double length_m() const { return squares_x * square_m + 2 * margin_m; }
  [[nodiscard]] double width_m() const { return squares_y * square_m + 2 * margin_m; }
};

using SceneObject = std::variant<Marker, CrackedPanel, Pipe, Bottle, Jellyfish, Chessboard>;

// What the synthetic cameras see: a flat, textured seabed, the water, the objects. Plain data:
// the renderer takes whatever scene it is given.
struct Scene {
  double seabed_depth_m = 5.0;
  std::uint64_t seabed_seed = 1;  // same seed -> same seabed texture
  // A featureless seabed (fine silt of one albedo, no ripples, stones or shells): what a
  // down-looking camera cannot hold a station over.
  bool bare_seabed = false;
  Albedo bare_albedo{0.30, 0.36, 0.38};
  WaterParams water;
  std::vector<SceneObject> objects;

  // The scene near the origin that the simulator starts in: the vehicle at 2.5 m depth at
  // x = y = 0 heading north sees every object below from a couple of metres up.
  static Scene default_scene();
  // Throws std::invalid_argument naming the object (by id) and the field that is wrong.
  void validate() const;
  // The physical size of every class whose objects are flat plates of one size (the markers:
  // a plate's side, a circle's diameter), by class: what a detection of one is ranged from.
  // A class whose objects differ in size, and the other objects (a bottle or a pipe lying at
  // any angle, a pulsing jellyfish: no one extent faces the camera), are left out.
  [[nodiscard]] std::map<std::string, double> known_sizes() const;
  // Every class name the scene's objects have.
  [[nodiscard]] std::set<std::string> classes() const;
};

}  // namespace scorpion::vehicle::sim::render
