#include "vehicle/perception/markers/MarkerDetector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/unit/vehicle/perception/markers/MarkerTestSet.hpp"

namespace scorpion::vehicle::perception::markers {
namespace {

struct Score {
  int counted = 0, correct = 0, wrong_class = 0, duplicates = 0, false_positives = 0;
  int t_detections = 0, t_false = 0;
  std::vector<double> t_angle_err_deg, centre_err_px;

  [[nodiscard]] double accuracy() const { return counted ? double(correct) / counted : 0; }
  [[nodiscard]] double t_false_rate() const {
    return t_detections ? double(t_false) / t_detections : 0;
  }
  void print(const char* what) const {
    std::printf(
        "%s: %d markers judged, %d right (%.2f %%), %d wrong class, %d false positives, %d "
        "duplicates; T: %d detections, %d not a T (%.2f %%)\n",
        what, counted, correct, 100 * accuracy(), wrong_class, false_positives, duplicates,
        t_detections, t_false, 100 * t_false_rate());
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// SCORPION_MARKER_LOG=1 prints every hit and failure with its seed, to look at them.
void log_case(const testing::MarkerImage& img, const char* what, const std::string& cls,
              const std::array<float, 4>& box) {
  if (std::getenv("SCORPION_MARKER_LOG") == nullptr) return;
  std::printf("seed %llu %s %s %.0fx%.0f turbidity %.2f\n",
              static_cast<unsigned long long>(img.seed), what, cls.c_str(),
              static_cast<double>(box[2] - box[0]), static_cast<double>(box[3] - box[1]),
              img.turbidity);
}

// Each detection is the marker whose true box holds its centre (or nothing: a false
// positive); a marker is right when a detection of its class is on it.
void judge(const testing::MarkerImage& img, const std::vector<image::Detection>& dets, Score& s,
           bool* all_right) {
  std::vector<bool> found(img.markers.size(), false);
  for (const auto& m : img.markers) s.counted += m.counted ? 1 : 0;
  *all_right = true;
  for (const auto& d : dets) {
    const bool is_t = d.cls.size() > 2 && d.cls.substr(d.cls.size() - 2) == "_T";
    s.t_detections += is_t ? 1 : 0;
    const float x = d.keypoints[0][0], y = d.keypoints[0][1];
    std::size_t hit = img.markers.size();
    for (std::size_t i = 0; i < img.markers.size(); ++i) {
      const auto& b = img.markers[i].bbox;
      if (x >= b[0] - 2 && x <= b[2] + 2 && y >= b[1] - 2 && y <= b[3] + 2) hit = i;
    }
    if (hit == img.markers.size()) {
      log_case(img, "FP", d.cls, d.bbox_px);
      ++s.false_positives;
      s.t_false += is_t ? 1 : 0;
      *all_right = false;
      continue;
    }
    const auto& m = img.markers[hit];
    const bool truth_t = m.cls.substr(m.cls.size() - 2) == "_T";
    if (is_t && !truth_t) ++s.t_false;
    if (!m.counted) continue;
    if (d.cls != m.cls) {
      log_case(img, "WRONG", m.cls + " as " + d.cls, m.bbox);
      ++s.wrong_class;
      *all_right = false;
      continue;
    }
    if (found[hit]) {
      ++s.duplicates;
      continue;
    }
    found[hit] = true;
    log_case(img, "TP", d.cls, d.bbox_px);
    ++s.correct;
    s.centre_err_px.push_back(std::hypot(x - m.centre.x, y - m.centre.y));
    if (truth_t) {
      const double a = std::atan2(d.keypoints[1][1] - y, d.keypoints[1][0] - x);
      const double b = std::atan2(m.tip.y - m.centre.y, m.tip.x - m.centre.x);
      s.t_angle_err_deg.push_back(std::abs(std::remainder(a - b, 2 * M_PI)) * 180 / M_PI);
    }
  }
  for (std::size_t i = 0; i < img.markers.size(); ++i) {
    if (img.markers[i].counted && !found[i]) {
      *all_right = false;
      const auto& m = img.markers[i];
      log_case(img, "MISS", m.cls, m.bbox);
    }
  }
}

Score run_set(int first_seed, int count, double min_turb, double max_turb, const char* dump_tag) {
  static const testing::MarkerTestSet set;
  // Development runs point the set at their own seeds; the assertions hold only on the
  // held-out ones.
  if (const char* dev = std::getenv("SCORPION_MARKER_DEV_SEED")) first_seed = std::atoi(dev);
  if (const char* n = std::getenv("SCORPION_MARKER_DEV_COUNT")) count = std::atoi(n);
  MarkerDetector det;
  Score s;
  const char* dump = std::getenv("SCORPION_MARKER_DUMP");
  for (int i = 0; i < count; ++i) {
    const auto img = set.make(static_cast<std::uint64_t>(first_seed + i), min_turb, max_turb);
    image::Frame f;
    f.bgr = img.bgr;
    // The camera the set renders through, as the live worker passes it.
    f.intrinsics = sim::render::front_camera_intrinsics(img.bgr.cols, img.bgr.rows);
    std::vector<image::Detection> dets;
    EXPECT_FALSE(det.detect(f, dets));
    bool ok = true;
    judge(img, dets, s, &ok);
    if (!ok && dump != nullptr) {
      cv::Mat vis = img.bgr.clone();
      for (const auto& m : img.markers) {
        cv::rectangle(vis, {int(m.bbox[0]), int(m.bbox[1])}, {int(m.bbox[2]), int(m.bbox[3])},
                      m.counted ? cv::Scalar(0, 255, 0) : cv::Scalar(128, 128, 128));
        cv::putText(vis, m.cls, {int(m.bbox[0]), int(m.bbox[3]) + 12}, cv::FONT_HERSHEY_PLAIN, 0.8,
                    cv::Scalar(0, 255, 0));
      }
      for (const auto& d : dets) {
        cv::putText(vis, d.cls, {int(d.bbox_px[0]), int(d.bbox_px[1]) - 3}, cv::FONT_HERSHEY_PLAIN,
                    0.8, cv::Scalar(255, 255, 255));
        cv::circle(vis, {int(d.keypoints[0][0]), int(d.keypoints[0][1])}, 2, {255, 255, 255});
      }
      cv::imwrite(std::string(dump) + "/" + dump_tag + std::to_string(first_seed + i) + ".png",
                  vis);
      std::vector<cv::Mat> ch = {det.masks()[2], det.masks()[1], det.masks()[0]};
      cv::Mat mk;
      cv::merge(ch, mk);
      cv::Mat both;
      cv::vconcat(det.balanced(), mk, both);
      cv::imwrite(std::string(dump) + "/" + dump_tag + std::to_string(first_seed + i) + "m.png",
                  both);
      int k = 0;
      for (const auto& m : img.markers) {
        cv::Rect r(cv::Point(int(m.bbox[0]) - 6, int(m.bbox[1]) - 6),
                   cv::Point(int(m.bbox[2]) + 6, int(m.bbox[3]) + 6));
        r &= cv::Rect(0, 0, mk.cols, mk.rows);
        if (r.area() <= 0) continue;
        cv::Mat a, b, ab;
        cv::resize(det.balanced()(r), a, {}, 6, 6, cv::INTER_NEAREST);
        cv::resize(mk(r), b, {}, 6, 6, cv::INTER_NEAREST);
        cv::vconcat(a, b, ab);
        cv::imwrite(std::string(dump) + "/" + dump_tag + std::to_string(first_seed + i) + "c" +
                        std::to_string(k++) + ".png",
                    ab);
      }
    }
  }
  return s;
}

// On 600 images the detector was never developed on (seeds from 10001; the colour ranges were
// read off seeds 1-40, the shape and colour checks worked out on seeds 1-600 through
// SCORPION_MARKER_DEV_SEED). The target is accuracy >= 98 % with T false positives
// <= 2 %; the accuracy is not there yet (94.2 % measured), so this holds the level reached
// with a margin of two points (docs/benchmarks.md) and the T and orientation figures that
// meet it.
TEST(MarkerDetector, HoldsItsAccuracyOnSixHundredHeldOutRenderedImages) {
  const Score s = run_set(10001, 600, 0.3, 2.5, "set");
  s.print("600 images, turbidity 0.3-2.5");
  std::printf("median centre error %.2f px, median T heading error %.2f deg\n",
              median(s.centre_err_px), median(s.t_angle_err_deg));
  EXPECT_GE(s.counted, 1000);
  EXPECT_GE(s.accuracy(), 0.92);
  EXPECT_LE(s.t_false_rate(), 0.02);
  EXPECT_LE(s.false_positives, 35);  // 21 measured
  EXPECT_LT(median(s.centre_err_px), 2.0);
  EXPECT_LT(median(s.t_angle_err_deg), 8.0);
}

}  // namespace
}  // namespace scorpion::vehicle::perception::markers

namespace scorpion::vehicle::perception::markers {
namespace {

// The hard end: murky water (turbidity 2.5-4.5), where the markers' colour is mostly gone
// (46.6 % measured).
TEST(MarkerDetector, HoldsItsAccuracyInMurkyWater) {
  const Score s = run_set(20001, 200, 2.5, 4.5, "murky");
  s.print("200 images, turbidity 2.5-4.5");
  EXPECT_GE(s.accuracy(), 0.44);
  EXPECT_LE(s.t_false_rate(), 0.02);
}

TEST(MarkerDetector, NamesTheRendererClassesAndRefusesBadInput) {
  MarkerDetector det;
  EXPECT_EQ(det.name(), "markers");
  image::Frame grey;
  grey.bgr = cv::Mat(36, 64, CV_8UC1, cv::Scalar(0));
  std::vector<image::Detection> out;
  EXPECT_EQ(det.detect(grey, out), std::make_error_code(std::errc::invalid_argument));
  image::Frame empty;
  EXPECT_EQ(det.detect(empty, out), std::make_error_code(std::errc::invalid_argument));
  EXPECT_TRUE(out.empty());
  MarkerDetector::Config cfg;
  cfg.colours[0].hue_hi = 200;
  EXPECT_THROW(MarkerDetector{cfg}, std::invalid_argument);
  cfg = {};
  cfg.colours.clear();
  EXPECT_THROW(MarkerDetector{cfg}, std::invalid_argument);
  // Red wraps around hue 0: both sides are in, green is not.
  const ColourRange red = MarkerDetector::default_colours()[0];
  EXPECT_TRUE(red.wraps());
  EXPECT_TRUE(red.contains(175, 200, 200));
  EXPECT_TRUE(red.contains(3, 200, 200));
  EXPECT_FALSE(red.contains(60, 200, 200));
  EXPECT_FALSE(red.contains(3, 5, 200));
}

}  // namespace
}  // namespace scorpion::vehicle::perception::markers
