#include "server/tools/StitchCommand.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <ostream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "server/tools/CliArgs.hpp"
#include "vehicle/calibration/CalibrationFile.hpp"
#include "vehicle/photosphere/PhotosphereStitcher.hpp"

namespace scorpion::server::tools {

namespace ps = vehicle::photosphere;
using nlohmann::json;

namespace {
const char* kUsage =
    "usage: scorpion stitch --dir DIR --out PANO.jpg [--calib CAMERA.yml] [--width N] [--json]\n"
    "       (the PNG and JPEG photos of DIR in name order; --width: the picture's at most, "
    "default 4096)\n";

bool is_image(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}
}  // namespace

int stitch_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs a("stitch", kUsage, err);
  if (!a.parse(args, {"--dir", "--out", "--calib", "--width"}, {"--json"})) return 2;
  if (!a.require({"--dir", "--out"})) return 2;
  long width = 4096;
  if (!a.integer("--width", 256, 16384, width)) return 2;
  if (width % 2 != 0) {
    a.fail("--width", "must be even (the picture is 2:1)");
    return 2;
  }
  ps::PhotosphereStitcher::Options options;
  options.max_width = static_cast<int>(width);
  if (a.has("--calib")) {
    std::string why;
    options.camera = vehicle::calibration::CalibrationFile::load(a.value("--calib"), why);
    if (!options.camera) {
      a.fail("--calib", why);
      return 2;
    }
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
  if (files.size() < 2) {
    a.fail("--dir", "'" + dir.string() + "' holds " + std::to_string(files.size()) +
                        " .png or .jpg photos; a photosphere needs at least 2 that overlap");
    return 2;
  }
  std::vector<ps::SphereFrame> frames;
  std::vector<std::string> names;
  for (const auto& f : files) {
    cv::Mat img = cv::imread(f.string(), cv::IMREAD_COLOR);
    if (img.empty()) {
      err << "scorpion stitch: " << f.string() << " is not a readable image; skipped\n";
      continue;
    }
    if (!frames.empty() && img.size() != frames[0].bgr.size()) {
      err << "scorpion stitch: " << f.string() << " is " << img.cols << "x" << img.rows
          << ", the first photo " << frames[0].bgr.cols << "x" << frames[0].bgr.rows
          << ": every photo must come from the same camera at the same size\n";
      return 2;
    }
    frames.push_back({std::move(img), std::nullopt});
    names.push_back(f.filename().string());
  }
  const auto start = std::chrono::steady_clock::now();
  const auto r = ps::PhotosphereStitcher(options).stitch(frames);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!r.ok) {
    err << "scorpion stitch: " << r.error << "\n";
    return 3;
  }
  const std::string path = a.value("--out");
  bool written = false;
  try {
    written = cv::imwrite(path, r.pano, {cv::IMWRITE_JPEG_QUALITY, 90});
  } catch (const cv::Exception&) {
    written = false;
  }
  if (!written) {
    a.fail("--out", "cannot write '" + path + "' (a .jpg in a folder that exists)");
    return 2;
  }
  const auto placed = std::count_if(r.frames.begin(), r.frames.end(),
                                    [](const ps::FrameSolution& s) { return s.placed; });
  if (a.has("--json")) {
    json photos = json::array();
    for (std::size_t i = 0; i < r.frames.size(); ++i) {
      const auto& s = r.frames[i];
      photos.push_back({{"name", names[i]},
                        {"placed", s.placed},
                        {"heading_deg", s.heading_deg},
                        {"elevation_deg", s.elevation_deg},
                        {"matched_pairs", s.matched_pairs},
                        {"gain", s.gain}});
    }
    out << json{{"out", path},
                {"width", r.pano.cols},
                {"height", r.pano.rows},
                {"photos", photos},
                {"placed", placed},
                {"pairs", r.pairs},
                {"focal_px", r.focal_px},
                {"rms_px", r.rms_px},
                {"loop_closed", r.loop_closed},
                {"loop_rms_px", r.loop_rms_px},
                {"coverage_deg", r.coverage_deg},
                {"seconds", seconds}}
               .dump(2)
        << "\n";
    return 0;
  }
  out << std::fixed << std::setprecision(2) << "scorpion stitch: " << placed << " of "
      << frames.size() << " photos placed, " << r.pairs << " overlapping pairs, focal "
      << r.focal_px << " px, residual " << r.rms_px << " px, " << r.coverage_deg
      << " deg of heading covered\n"
      << "  loop " << (r.loop_closed ? "closed" : "open") << " (last to first " << r.loop_rms_px
      << " px)\n";
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const auto& s = r.frames[i];
    out << "    " << names[i] << "  ";
    if (s.placed) {
      out << "heading " << s.heading_deg << " deg  elevation " << s.elevation_deg << " deg\n";
    } else {
      out << "not placed (overlaps no other photo)\n";
    }
  }
  out << "  wrote " << path << " (" << r.pano.cols << "x" << r.pano.rows << ") in " << seconds
      << " s\n";
  return 0;
}

}  // namespace scorpion::server::tools
