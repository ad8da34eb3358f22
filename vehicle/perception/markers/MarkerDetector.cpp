#include "vehicle/perception/markers/MarkerDetector.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vehicle/perception/markers/PlainShape.hpp"
#include "vehicle/perception/markers/TOnPlate.hpp"
#include "vehicle/perception/markers/TShape.hpp"

namespace scorpion::vehicle::perception::markers {

std::vector<ColourRange> MarkerDetector::default_colours() {
  return {{"red", 158, 8, 18, 60}, {"yellow", 20, 50, 22, 60}, {"blue", 100, 132, 24, 60}};
}

std::string MarkerDetector::Config::problem() const {
  if (colours.empty()) return "markers: colours must name at least one colour range";
  for (const auto& c : colours) {
    if (auto p = c.problem(); !p.empty()) return "markers: " + p;
  }
  if (max_work_width < 64) return "markers: max_work_width must be at least 64 px";
  if (min_area_px < 4) return "markers: min_area_px must be at least 4";
  if (!(min_chroma_contrast >= 0 && min_chroma_contrast < 1)) {
    return "markers: min_chroma_contrast must be within 0..1";
  }
  if (!(min_confidence >= 0 && min_confidence <= 1)) {
    return "markers: min_confidence must be within 0..1";
  }
  return {};
}

MarkerDetector::MarkerDetector() : MarkerDetector(Config{}) {}

MarkerDetector::MarkerDetector(Config config) : config_(std::move(config)) {
  if (auto p = config_.problem(); !p.empty()) throw std::invalid_argument(p);
  kernel_ = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  masks_.resize(config_.colours.size());
}

void MarkerDetector::segment(const cv::Mat& work) {
  if (config_.local_white_balance) {
    // The background's colour at the scale of a few markers: each channel divided by it, so
    // a marker is judged against the water and seabed around it, not against white.
    cv::resize(work, small_, {std::max(1, work.cols / 32), std::max(1, work.rows / 32)}, 0, 0,
               cv::INTER_AREA);
    cv::blur(small_, small_, {3, 3});
    cv::resize(small_, background_, work.size(), 0, 0, cv::INTER_LINEAR);
    cv::divide(work, background_, balanced_, 128.0);
  } else {
    balanced_ = work;
  }
  cv::cvtColor(balanced_, hsv_, cv::COLOR_BGR2HSV);
  for (std::size_t i = 0; i < config_.colours.size(); ++i) {
    const ColourRange& c = config_.colours[i];
    cv::Mat& mask = masks_[i];
    if (c.wraps()) {
      cv::inRange(hsv_, cv::Scalar(c.hue_lo, c.sat_min, c.val_min), cv::Scalar(179, 255, 255),
                  mask);
      cv::inRange(hsv_, cv::Scalar(0, c.sat_min, c.val_min), cv::Scalar(c.hue_hi, 255, 255),
                  scratch_);
      cv::bitwise_or(mask, scratch_, mask);
    } else {
      cv::inRange(hsv_, cv::Scalar(c.hue_lo, c.sat_min, c.val_min), cv::Scalar(c.hue_hi, 255, 255),
                  mask);
    }
    // Opening drops speckle (sand grains of the hue), closing fills pinholes in a marker.
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel_);
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernel_);
  }
}

double MarkerDetector::chroma_contrast(const std::vector<cv::Point>& contour, const cv::Rect& box) {
  const int ring = std::max(2, std::min(box.width, box.height) / 4);
  const cv::Rect roi =
      cv::Rect(box.x - ring, box.y - ring, box.width + 2 * ring, box.height + 2 * ring) &
      cv::Rect(0, 0, balanced_.cols, balanced_.rows);
  inside_.create(roi.size(), CV_8U);
  inside_.setTo(0);
  cv::drawContours(inside_, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255),
                   cv::FILLED, cv::LINE_8, cv::noArray(), 0, -roi.tl());
  cv::dilate(inside_, around_,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * ring + 1, 2 * ring + 1}));
  cv::subtract(around_, inside_, around_);
  const cv::Scalar in = cv::mean(balanced_(roi), inside_);
  const cv::Scalar out = cv::mean(balanced_(roi), around_);
  auto chroma = [](const cv::Scalar& c) {
    const double sum = std::max(1.0, c[0] + c[1] + c[2]);
    return cv::Point2d(c[2] / sum, c[1] / sum);
  };
  return cv::norm(chroma(in) - chroma(out));
}

void MarkerDetector::find_candidates() {
  candidates_.clear();
  for (std::size_t i = 0; i < masks_.size(); ++i) {
    contours_.clear();
    cv::findContours(masks_[i], contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    for (auto& contour : contours_) {
      if (cv::contourArea(contour) < config_.min_area_px) continue;
      std::optional<ShapeFit> fit = TShape::fit(contour);
      if (!fit) fit = PlainShape::fit(contour);
      if (!fit || fit->confidence < config_.min_confidence) continue;
      const cv::Rect box = cv::boundingRect(contour);
      const double chroma = chroma_contrast(contour, box);
      if (chroma < config_.min_chroma_contrast) continue;
      // Evidence from the colour as much as from the shape: a marker 4 points of chromaticity
      // off its surroundings is as clear as they come.
      fit->confidence *= static_cast<float>(std::min(1.0, chroma / 0.04));
      candidates_.push_back({i, *fit, std::move(contour), box});
    }
  }
  // A T's plate is a square of another colour with the T inside: the T speaks for both.
  std::vector<bool> drop(candidates_.size(), false);
  // The marker is the plate with its T (the renderer's box is the plate's).
  for (std::size_t a = 0; a < candidates_.size(); ++a) {
    if (candidates_[a].fit.shape == MarkerShape::kT) continue;
    for (auto& t : candidates_) {
      if (t.fit.shape != MarkerShape::kT || t.colour == candidates_[a].colour) continue;
      if (cv::pointPolygonTest(candidates_[a].contour, t.fit.centre, false) >= 0) {
        drop[a] = true;
        t.box |= candidates_[a].box;
      }
    }
  }
  // A plate no T outline was found on is read with the perspective undone (a small T at a
  // slant is a few pixels of bar and stem). Plates are outlined in all the colours together:
  // where the T's bar comes near the plate's edge, the plate's own colour is broken there.
  union_ = masks_[0].clone();
  for (std::size_t c = 1; c < masks_.size(); ++c) cv::bitwise_or(union_, masks_[c], union_);
  contours_.clear();
  cv::findContours(union_, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const std::size_t found = candidates_.size();
  for (auto& contour : contours_) {
    if (cv::contourArea(contour) < 4 * config_.min_area_px) continue;
    const auto plate = PlainShape::fit(contour);
    if (!plate || plate->shape != MarkerShape::kSquare) continue;
    bool has_t = false;
    for (std::size_t a = 0; a < found; ++a) {
      has_t = has_t || (candidates_[a].fit.shape == MarkerShape::kT &&
                        cv::pointPolygonTest(contour, candidates_[a].fit.centre, false) >= 0);
    }
    if (has_t) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(contour, hull);
    const std::vector<cv::Point> quad = PlainShape::four_corners(hull);
    if (quad.size() != 4) continue;
    const std::array<cv::Point2f, 4> corners = {cv::Point2f(quad[0]), cv::Point2f(quad[1]),
                                                cv::Point2f(quad[2]), cv::Point2f(quad[3])};
    std::optional<ShapeFit> best;
    std::size_t best_colour = 0;
    for (std::size_t c = 0; c < masks_.size(); ++c) {
      auto t = TOnPlate::read(masks_[c], corners);
      if (t && (!best || t->confidence > best->confidence)) {
        best = t;
        best_colour = c;
      }
    }
    if (!best) continue;
    for (std::size_t a = 0; a < found; ++a) {
      if (cv::pointPolygonTest(contour, candidates_[a].fit.centre, false) >= 0) drop[a] = true;
    }
    const cv::Rect box = cv::boundingRect(contour);
    candidates_.push_back({best_colour, *best, std::move(contour), box});
    drop.push_back(false);
  }
  std::size_t k = 0;
  for (std::size_t a = 0; a < candidates_.size(); ++a) {
    if (!drop[a]) candidates_[k++] = std::move(candidates_[a]);
  }
  candidates_.resize(k);
}

std::error_code MarkerDetector::detect(const image::Frame& frame,
                                       std::vector<image::Detection>& out) {
  if (frame.bgr.empty() || frame.bgr.type() != CV_8UC3) {
    return std::make_error_code(std::errc::invalid_argument);
  }
  // The shape checks assume a pinhole (a square's sides straight): a frame through a lens
  // that distorts is undistorted first and the results mapped back onto it.
  const bool lens = undistorter_.prepare(frame.intrinsics, frame.bgr.size());
  if (lens) undistorter_.undistort(frame.bgr, straight_);
  const cv::Mat& source = lens ? straight_ : frame.bgr;
  const int factor = (source.cols + config_.max_work_width - 1) / config_.max_work_width;
  if (factor > 1) {
    cv::resize(source, work_, {frame.bgr.cols / factor, frame.bgr.rows / factor}, 0, 0,
               cv::INTER_AREA);
  } else {
    work_ = source;
  }
  segment(work_);
  find_candidates();
  const auto sx = static_cast<float>(frame.bgr.cols) / static_cast<float>(work_.cols);
  const auto sy = static_cast<float>(frame.bgr.rows) / static_cast<float>(work_.rows);
  int id = 0;
  for (const Candidate& c : candidates_) {
    image::Detection d;
    d.detector = kName;
    d.cls = "marker_" + config_.colours[c.colour].name + "_" + std::string(shape_name(c.fit.shape));
    d.id = ++id;
    d.bbox_px = {static_cast<float>(c.box.x) * sx, static_cast<float>(c.box.y) * sy,
                 static_cast<float>(c.box.x + c.box.width) * sx,
                 static_cast<float>(c.box.y + c.box.height) * sy};
    d.score = std::clamp(c.fit.confidence, 0.0f, 1.0f);
    // Pixel centres: +0.5 at the working scale, back to the frame's.
    d.keypoints = {{(c.fit.centre.x + 0.5f) * sx - 0.5f, (c.fit.centre.y + 0.5f) * sy - 0.5f},
                   {(c.fit.tip.x + 0.5f) * sx - 0.5f, (c.fit.tip.y + 0.5f) * sy - 0.5f}};
    if (lens) {
      for (auto& kp : d.keypoints) {
        const cv::Point2f p = undistorter_.to_distorted({kp[0], kp[1]});
        kp = {p.x, p.y};
      }
      // The box mapped back: its outline, sampled (through the lens its sides bow).
      const auto b = d.bbox_px;
      float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
      for (int i = 0; i <= 8; ++i) {
        const float f = static_cast<float>(i) / 8;
        for (const cv::Point2f q : {cv::Point2f(b[0] + f * (b[2] - b[0]), b[1]),
                                    cv::Point2f(b[0] + f * (b[2] - b[0]), b[3]),
                                    cv::Point2f(b[0], b[1] + f * (b[3] - b[1])),
                                    cv::Point2f(b[2], b[1] + f * (b[3] - b[1]))}) {
          const cv::Point2f p = undistorter_.to_distorted(q);
          x0 = std::min(x0, p.x);
          y0 = std::min(y0, p.y);
          x1 = std::max(x1, p.x);
          y1 = std::max(y1, p.y);
        }
      }
      d.bbox_px = {x0, y0, x1, y1};
    }
    out.push_back(std::move(d));
  }
  return {};
}

}  // namespace scorpion::vehicle::perception::markers
