#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vehicle/image/Detection.hpp"
#include "vehicle/image/FrameInfo.hpp"

namespace scorpion::server::recording {

// The detection log's CSV (RFC 4180), one row per detection, pure. Times are the frame's
// capture times, so rows line up with the video and every other log of the dive by either clock:
//   t_utc_us,t_mono_ns,camera,seq,detector,class,score,x0_px,y0_px,x1_px,y1_px,track_id,
//   object_id,distance_m,distance_sigma_m,keypoints_px,polyline_px,endpoints_px
// Points are "x:y" pairs separated by spaces (no commas, so no quoting), to 0.1 px.
class DetectionCsv {
 public:
  [[nodiscard]] static std::string header();
  // Appends one line per detection of the frame (none for an empty frame).
  static void append_rows(std::string& out, std::string_view camera,
                          const vehicle::image::FrameInfo& frame,
                          const std::vector<vehicle::image::Detection>& detections);
  // A field quoted when it holds a comma, a quote or a line break.
  static void append_field(std::string& out, std::string_view text);
};

}  // namespace scorpion::server::recording
