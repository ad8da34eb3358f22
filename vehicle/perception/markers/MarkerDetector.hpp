#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vehicle/image/Undistorter.hpp"
#include "vehicle/perception/Detector.hpp"
#include "vehicle/perception/markers/ColourRange.hpp"
#include "vehicle/perception/markers/ShapeFit.hpp"

namespace scorpion::vehicle::perception::markers {

// The colour markers on the seabed (red, blue and yellow Ts, squares and circles): each
// colour segmented in HSV after a local white balance (underwater, a marker's colour only
// stands out against the water's cast around it), cleaned by morphology, its outlines checked
// for a shape (TShape, PlainShape) and for a colour of their own against the ring around them.
// A T's plate is a square of another colour around it and is not reported on its own; a plate
// no T outline was found on is read through its homography (TOnPlate). Classes as the renderer
// names them: marker_<colour>_<T|square|circle>; the box of a T is its plate's; keypoints: the
// centre and the orientation's tip.
class MarkerDetector : public Detector {
 public:
  static constexpr const char* kName = "markers";

  struct Config {
    std::vector<ColourRange> colours = default_colours();
    // Frames wider than this are shrunk by a whole factor first (markers are tens of pixels
    // wide; the finer pixels only cost time).
    int max_work_width = 640;
    int min_area_px = 70;  // outline area at the working resolution
    bool local_white_balance = true;
    // How far (in rg chromaticity) a candidate's mean colour must be from the ring of pixels
    // around it: a shadow or a pebble has the seabed's chromaticity, only darker; a marker,
    // faint or not, has its own. 0.012: below every true marker on the development seeds.
    double min_chroma_contrast = 0.012;
    float min_confidence = 0.05f;

    // "" or the first problem, naming the field.
    [[nodiscard]] std::string problem() const;
  };
  // Ranges for frames after the local white balance.
  static std::vector<ColourRange> default_colours();

  // Throws std::invalid_argument with Config::problem() (a start-up path).
  MarkerDetector();
  explicit MarkerDetector(Config config);

  [[nodiscard]] std::string_view name() const override { return kName; }
  // Frames that are not CV_8UC3 (or empty) are refused with invalid_argument.
  std::error_code detect(const image::Frame& frame, std::vector<image::Detection>& out) override;

  [[nodiscard]] const Config& config() const { return config_; }
  // The last frame's colour masks at the working resolution, in the order of the colours.
  [[nodiscard]] const std::vector<cv::Mat>& masks() const { return masks_; }
  // The last frame after the local white balance, at the working resolution.
  [[nodiscard]] const cv::Mat& balanced() const { return balanced_; }

 private:
  struct Candidate {
    std::size_t colour = 0;
    ShapeFit fit;
    std::vector<cv::Point> contour;
    cv::Rect box;
  };

  void segment(const cv::Mat& work);
  void find_candidates();
  // The rg chromaticity distance between a candidate's mean colour and its surroundings'.
  double chroma_contrast(const std::vector<cv::Point>& contour, const cv::Rect& box);

  Config config_;
  cv::Mat work_, small_, background_, balanced_, hsv_, scratch_, straight_;
  image::Undistorter undistorter_;
  std::vector<cv::Mat> masks_;
  cv::Mat kernel_, inside_, around_, union_;
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<Candidate> candidates_;
};

}  // namespace scorpion::vehicle::perception::markers
