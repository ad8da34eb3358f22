#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scorpion::vehicle::image {

// One thing seen in one frame by one detector. It crosses from a detector's worker thread to
// the network thread for every frame, so the common case (a box, no points) allocates nothing:
// short strings stay in the string's own buffer and empty vectors own no memory.
struct Detection {
  using Point = std::array<float, 2>;  // x, y in px

  std::string detector;  // who made it: "truth", "blob", ...
  std::string cls;
  int id = 0;                      // the detector's own id for the object (stable for truth)
  std::uint64_t track_id = 0;      // 0: not tracked
  std::array<float, 4> bbox_px{};  // x0, y0, x1, y1 in the frame
  float distance_m = 0;            // 0: unknown
  float distance_sigma_m = 0;      // its one-sigma error when estimated; 0: none given
  float score = 1;                 // 0..1
  std::vector<Point> keypoints;    // named points of the class, in the class's order
  // A line object's axis (x0, y0, x1, y1 px), unclipped: it may lie outside the frame.
  std::optional<std::array<float, 4>> endpoints_px;
  std::vector<Point> polyline;  // an open curve along the object (a crack)
};

}  // namespace scorpion::vehicle::image
