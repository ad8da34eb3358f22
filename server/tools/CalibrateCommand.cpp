#include "server/tools/CalibrateCommand.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iomanip>
#include <ostream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "server/tools/CliArgs.hpp"
#include "vehicle/calibration/CalibrationFile.hpp"
#include "vehicle/calibration/ChessboardCalibrator.hpp"

namespace scorpion::server::tools {

namespace vc = vehicle::calibration;
using nlohmann::json;

namespace {
const char* kUsage =
    "usage: scorpion calibrate --dir DIR --board COLSxROWS --square METRES [--out FILE.yml] "
    "[--json]\n"
    "       (inner corners, e.g. --board 9x6 --square 0.025; PNG and JPEG views of DIR)\n";

bool is_image(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

json result_json(const vc::CalibrationResult& r, const std::string& saved) {
  const auto& k = r.intrinsics;
  json views = json::array();
  for (const auto& v : r.views) views.push_back({{"name", v.name}, {"rms_px", v.rms_px}});
  return {{"width", k.width},
          {"height", k.height},
          {"fx", k.fx},
          {"fy", k.fy},
          {"cx", k.cx},
          {"cy", k.cy},
          {"distortion", k.distortion},
          {"rms_px", r.rms_px},
          {"views", views},
          {"rejected", r.rejected},
          {"file", saved}};
}
}  // namespace

int calibrate_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs a("calibrate", kUsage, err);
  if (!a.parse(args, {"--dir", "--board", "--square", "--out"}, {"--json"})) return 2;
  if (!a.require({"--dir", "--board", "--square"})) return 2;
  double square = 0;
  if (!a.number("--square", square)) return 2;
  std::string why;
  const auto board = vc::BoardSpec::parse(a.value("--board"), square, why);
  if (!board) {
    a.fail("--board", why);
    return 2;
  }
  const std::filesystem::path dir = a.value("--dir");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    a.fail("--dir", "'" + dir.string() + "' is not a folder");
    return 2;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && is_image(e.path())) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    a.fail("--dir", "'" + dir.string() + "' holds no .png or .jpg views");
    return 2;
  }
  vc::ChessboardCalibrator cal(*board);
  for (const auto& f : files) {
    const cv::Mat img = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
    if (img.empty()) {
      err << "scorpion calibrate: " << f.string() << " is not a readable image; skipped\n";
      continue;
    }
    try {
      cal.add_view(f.filename().string(), img);
    } catch (const std::invalid_argument& e) {
      err << "scorpion calibrate: " << e.what() << "\n";
      return 2;
    }
  }
  vc::CalibrationResult r;
  try {
    r = cal.solve();
  } catch (const std::runtime_error& e) {
    err << "scorpion calibrate: " << e.what() << "\n";
    return 3;
  }
  const std::string path = a.has("--out") ? a.value("--out") : (dir / "calibration.yml").string();
  if (!vc::CalibrationFile::save(path, r, why)) {
    err << "scorpion calibrate: " << why << "\n";
    return 3;
  }
  if (a.has("--json")) {
    out << result_json(r, path).dump(2) << "\n";
    return 0;
  }
  const auto& k = r.intrinsics;
  out << std::fixed << std::setprecision(3) << "scorpion calibrate: " << r.views.size() << " of "
      << files.size() << " views with the board (" << board->inner_cols << "x" << board->inner_rows
      << ", " << board->square_m << " m squares), " << k.width << "x" << k.height << " px\n"
      << "  fx " << k.fx << "  fy " << k.fy << "  cx " << k.cx << "  cy " << k.cy << "\n"
      << std::setprecision(6) << "  distortion k1 " << k.distortion[0] << "  k2 " << k.distortion[1]
      << "  p1 " << k.distortion[2] << "  p2 " << k.distortion[3] << "  k3 " << k.distortion[4]
      << "\n"
      << std::setprecision(3) << "  RMS reprojection error " << r.rms_px << " px\n";
  for (const auto& v : r.views) out << "    " << v.name << "  " << v.rms_px << " px\n";
  for (const auto& name : r.rejected) out << "    " << name << "  no board found\n";
  out << "  saved " << path << "\n";
  return 0;
}

}  // namespace scorpion::server::tools
