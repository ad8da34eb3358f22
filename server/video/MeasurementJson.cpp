#include "server/video/MeasurementJson.hpp"

namespace scorpion::server::video {

namespace vm = vehicle::measure;
using nlohmann::json;

const char* MeasurementJson::refinement_name(vm::ClickRefiner::Kind k) {
  switch (k) {
    case vm::ClickRefiner::Kind::kCorner:
      return "corner";
    case vm::ClickRefiner::Kind::kEdge:
      return "edge";
    case vm::ClickRefiner::Kind::kNone:
      break;
  }
  return "none";
}

json MeasurementJson::point(const vm::MeasuredPoint& p) {
  return {{"clicked", {p.clicked.x(), p.clicked.y()}},
          {"refined", {p.refined.x(), p.refined.y()}},
          {"undistorted", {p.undistorted.x(), p.undistorted.y()}},
          {"refinement", refinement_name(p.kind)},
          {"sigma_px", p.sigma_px}};
}

json MeasurementJson::measurement(const vm::FrameMeasurement& m) {
  json lengths = json::array();
  for (const auto& t : m.targets) {
    lengths.push_back({{"a", point(t.a)},
                       {"b", point(t.b)},
                       {"length_m", t.length.length_m},
                       {"sigma_m", t.length.sigma_m},
                       {"sigma_parts_m",
                        {{"click", t.length.click_m},
                         {"scale", t.length.scale_m},
                         {"obliquity", t.length.obliquity_m}}}});
  }
  return {{"reference",
           {{"a", point(m.reference_a)},
            {"b", point(m.reference_b)},
            {"length_m", m.reference_length_m}}},
          {"plane_distance_m", m.plane_distance_m},
          {"targets", lengths}};
}

}  // namespace scorpion::server::video
