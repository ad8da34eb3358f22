#include "server/tools/SynthCommand.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <ostream>

#include "server/tools/CliArgs.hpp"
#include "vehicle/calibration/CalibrationFile.hpp"
#include "vehicle/sim/dataset/ChessboardViews.hpp"
#include "vehicle/sim/dataset/DatasetWriter.hpp"

namespace scorpion::server::tools {

namespace vd = vehicle::sim::dataset;

namespace {
const char* kSynthUsage =
    "usage: scorpion synth --kind markers|cracks|objects --count N --seed S --out DIR\n"
    "                      [--turbidity MIN,MAX] [--distance MIN,MAX] [--light MIN,MAX]\n"
    "                      [--north MIN,MAX]  (seabed area, m of its 40.96 m period)\n"
    "       scorpion synth --kind chessboard --count N --seed S --out DIR [--camera front|wide]\n"
    "                      (calibration views of a 9x6 board of 25 mm squares, truth.yml the\n"
    "                      camera's true lens)\n";

// Calibration views: PNGs and the true camera, in the calibration file's format, beside them.
int chessboard_views(const std::string& camera, int count, std::uint64_t seed,
                     const std::string& dir, std::ostream& out, std::ostream& err) {
  try {
    const vd::ChessboardViews views(camera);
    std::filesystem::create_directories(dir);
    const auto set = views.render(count, seed);
    for (std::size_t i = 0; i < set.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "view-%03zu.png", i);
      const std::string path = (std::filesystem::path(dir) / name).string();
      if (!cv::imwrite(path, set[i].bgr)) {
        err << "scorpion synth: cannot write " << path << "\n";
        return 3;
      }
    }
    vehicle::calibration::CalibrationResult truth;
    truth.intrinsics = views.intrinsics();
    std::string why;
    const std::string truth_path = (std::filesystem::path(dir) / "truth.yml").string();
    if (!vehicle::calibration::CalibrationFile::save(truth_path, truth, why)) {
      err << "scorpion synth: " << why << "\n";
      return 3;
    }
    const auto& k = views.intrinsics();
    out << "scorpion synth: " << set.size() << " chessboard views through the " << camera
        << " camera (seed " << seed << ") in " << dir << "\n  truth: fx " << k.fx << " fy " << k.fy
        << " cx " << k.cx << " cy " << k.cy << " k1 " << k.distortion[0] << " k2 "
        << k.distortion[1] << " p1 " << k.distortion[2] << " p2 " << k.distortion[3] << " k3 "
        << k.distortion[4] << " (" << truth_path << ")\n";
    return 0;
  } catch (const std::exception& e) {
    err << "scorpion synth: " << e.what() << "\n";
    return 3;
  }
}
}  // namespace

int synth_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs a("synth", kSynthUsage, err);
  if (!a.parse(args,
               {"--kind", "--count", "--seed", "--out", "--turbidity", "--distance", "--light",
                "--north", "--camera"},
               {})) {
    return 2;
  }
  if (!a.require({"--kind", "--count", "--seed", "--out"})) return 2;
  if (a.value("--kind") == "chessboard") {
    long n = 0;
    unsigned long long s = 0;
    if (!a.integer("--count", 1, 500, n) || !a.unsigned_integer("--seed", s)) return 2;
    const std::string camera = a.has("--camera") ? a.value("--camera") : "front";
    if (camera != "front" && camera != "wide") {
      a.fail("--camera", "'" + camera + "' must be front or wide");
      return 2;
    }
    return chessboard_views(camera, static_cast<int>(n), s, a.value("--out"), out, err);
  }
  const auto kind = vd::parse_kind(a.value("--kind"));
  if (!kind) {
    err << "scorpion synth: --kind '" << a.value("--kind")
        << "' is not one of markers, cracks, objects, chessboard\n"
        << kSynthUsage;
    return 2;
  }
  long count = 0;
  unsigned long long seed = 0;
  vd::SamplerOptions options;
  if (!a.integer("--count", 1, 1000000, count) || !a.unsigned_integer("--seed", seed) ||
      !a.range("--turbidity", options.turbidity_min, options.turbidity_max) ||
      !a.range("--distance", options.distance_min_m, options.distance_max_m) ||
      !a.range("--light", options.light_min, options.light_max) ||
      !a.range("--north", options.north_min_m, options.north_max_m)) {
    return 2;
  }
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    err << "scorpion synth: " << e.what() << "\n" << kSynthUsage;
    return 2;
  }
  vd::DatasetWriter writer(*kind, seed, options, a.value("--out"));
  const int n = static_cast<int>(count);
  const auto sum = writer.write(n, [&](int i) {
    if ((i + 1) % 100 == 0 && i + 1 < n) out << "  " << i + 1 << " of " << n << "\n" << std::flush;
  });
  out << "scorpion synth: " << sum.images << " " << vd::to_string(*kind) << " images (seed " << seed
      << ", turbidity " << options.turbidity_min << ".." << options.turbidity_max << ") in "
      << a.value("--out") << "\n  labels:";
  for (const auto& [cls, k] : sum.labels) out << " " << cls << " " << k << ",";
  out << " unlabelled objects in view " << sum.unlabelled << "\n";
  return 0;
}

}  // namespace scorpion::server::tools
