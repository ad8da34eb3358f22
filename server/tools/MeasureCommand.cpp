#include "server/tools/MeasureCommand.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "server/tools/CliArgs.hpp"
#include "vehicle/calibration/CalibrationFile.hpp"
#include "vehicle/measure/FrameMeasurer.hpp"

namespace scorpion::server::tools {

namespace vm = vehicle::measure;
using nlohmann::json;

namespace {
const char* kUsage =
    "usage: scorpion measure --image F --calib C.yml --ref x1,y1,x2,y2,LENGTH_M\n"
    "                        --points x1,y1,x2,y2[,x1,y1,x2,y2...] [--no-refine]\n"
    "                        [--max-tilt DEG] [--json]\n"
    "       (pixels of the picture as it is, the lens not undone; the reference's length in "
    "metres)\n";

// Comma-separated numbers; false on anything that is not one.
bool numbers(const std::string& text, std::vector<double>& out) {
  out.clear();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) return false;
      out.push_back(v);
    } catch (const std::exception&) {
      return false;
    }
  }
  return !out.empty();
}

const char* kind_name(vm::ClickRefiner::Kind k) {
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

json point_json(const vm::MeasuredPoint& p) {
  return {{"clicked", {p.clicked.x(), p.clicked.y()}},
          {"refined", {p.refined.x(), p.refined.y()}},
          {"undistorted", {p.undistorted.x(), p.undistorted.y()}},
          {"refinement", kind_name(p.kind)},
          {"sigma_px", p.sigma_px}};
}
}  // namespace

int measure_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs a("measure", kUsage, err);
  if (!a.parse(args, {"--image", "--calib", "--ref", "--points", "--max-tilt"},
               {"--json", "--no-refine"})) {
    return 2;
  }
  if (!a.require({"--image", "--calib", "--ref", "--points"})) return 2;
  double max_tilt = 10;
  if (!a.number("--max-tilt", max_tilt)) return 2;
  if (!(max_tilt >= 0 && max_tilt < 80)) {
    a.fail("--max-tilt", "must be within 0..80 deg");
    return 2;
  }
  std::vector<double> ref, pts;
  if (!numbers(a.value("--ref"), ref) || ref.size() != 5) {
    a.fail("--ref", "give x1,y1,x2,y2,LENGTH_M: the reference's two ends (px) and its length (m)");
    return 2;
  }
  if (!(ref[4] > 0)) {
    a.fail("--ref", "the reference's length (the fifth number) must be positive metres");
    return 2;
  }
  if (!numbers(a.value("--points"), pts) || pts.size() % 4 != 0) {
    a.fail("--points", "give x1,y1,x2,y2 per target (a multiple of four numbers)");
    return 2;
  }
  std::string why;
  const auto k = vehicle::calibration::CalibrationFile::load(a.value("--calib"), why);
  if (!k) {
    err << "scorpion measure: --calib: " << why << "\n";
    return 3;
  }
  const cv::Mat img = cv::imread(a.value("--image"), cv::IMREAD_COLOR);
  if (img.empty()) {
    err << "scorpion measure: --image: '" << a.value("--image")
        << "' is not a readable picture (PNG or JPEG)\n";
    return 3;
  }
  std::vector<vm::PointPair> targets;
  for (std::size_t i = 0; i + 3 < pts.size(); i += 4) {
    targets.emplace_back(Eigen::Vector2d(pts[i], pts[i + 1]),
                         Eigen::Vector2d(pts[i + 2], pts[i + 3]));
  }
  vm::FrameMeasurement m;
  try {
    m = vm::FrameMeasurer(*k, max_tilt)
            .measure(img, {Eigen::Vector2d(ref[0], ref[1]), Eigen::Vector2d(ref[2], ref[3])},
                     ref[4], targets, !a.has("--no-refine"));
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string option = what.rfind("reference", 0) == 0 ? "--ref"
                               : what.rfind("targets", 0) == 0 ? "--points"
                                                               : "--image";
    a.fail(option, what);
    return 2;
  }
  if (a.has("--json")) {
    json lengths = json::array();
    for (const auto& t : m.targets) {
      lengths.push_back({{"a", point_json(t.a)},
                         {"b", point_json(t.b)},
                         {"length_m", t.length.length_m},
                         {"sigma_m", t.length.sigma_m},
                         {"sigma_parts_m",
                          {{"click", t.length.click_m},
                           {"scale", t.length.scale_m},
                           {"obliquity", t.length.obliquity_m}}}});
    }
    out << json{{"image", a.value("--image")},
                {"width", img.cols},
                {"height", img.rows},
                {"reference",
                 {{"a", point_json(m.reference_a)},
                  {"b", point_json(m.reference_b)},
                  {"length_m", m.reference_length_m}}},
                {"plane_distance_m", m.plane_distance_m},
                {"max_tilt_deg", max_tilt},
                {"targets", lengths}}
               .dump(2)
        << "\n";
    return 0;
  }
  out << std::fixed << std::setprecision(3) << "scorpion measure: reference "
      << m.reference_length_m << " m, its plane " << m.plane_distance_m << " m away\n";
  for (std::size_t i = 0; i < m.targets.size(); ++i) {
    const auto& t = m.targets[i];
    out << "  target " << i + 1 << ": " << std::setprecision(4) << t.length.length_m << " m +- "
        << t.length.sigma_m << " m (click " << t.length.click_m << ", scale " << t.length.scale_m
        << ", obliquity " << t.length.obliquity_m << ")" << std::setprecision(2) << "  points ("
        << t.a.refined.x() << ", " << t.a.refined.y() << ") " << kind_name(t.a.kind) << ", ("
        << t.b.refined.x() << ", " << t.b.refined.y() << ") " << kind_name(t.b.kind) << "\n";
  }
  return 0;
}

}  // namespace scorpion::server::tools
