#pragma once

#include "vehicle/sim/render/Scene.hpp"

namespace scorpion::vehicle::measure::testing {

// A square marker plate for the caliper's tests on renders: light teal on the darker gravel.
inline sim::render::Marker square_marker(int id, double north, double east, double size_m,
                                         double yaw_rad) {
  sim::render::Marker m;
  m.id = id;
  m.cls = "marker_square";
  m.shape = sim::render::MarkerShape::kSquare;
  m.centre_ne = {north, east};
  m.size_m = size_m;
  m.yaw_rad = yaw_rad;
  m.colour = {0.75, 0.70, 0.10};
  return m;
}

}  // namespace scorpion::vehicle::measure::testing
