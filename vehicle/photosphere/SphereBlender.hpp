#pragma once

#include <array>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "vehicle/photosphere/ExposureGains.hpp"
#include "vehicle/photosphere/SphereWarper.hpp"

namespace scorpion::vehicle::photosphere {

// Puts the warped frames together on the equirectangular picture, which goes round: each pixel
// belongs to the frame that sees it farthest from its edges (the seams run midway between
// frames), the gains of ExposureGains are applied, and OpenCV's multi-band blender mixes low
// frequencies over wide bands and detail over narrow ones. The picture's left and right edges
// are the same heading, so frames are laid on a canvas a margin wider on each side with copies
// one turn over; the crop of one turn out of its middle is seamless where the loop closes.
class SphereBlender {
 public:
  explicit SphereBlender(int bands = 5) : bands_(bands) {}

  // The overlap of each pair of frames on the picture (of the given width), going round.
  [[nodiscard]] static std::vector<Overlap> overlaps(const std::vector<WarpedFrame>& frames,
                                                     const std::vector<std::pair<int, int>>& pairs,
                                                     int width);

  // The picture (width x width / 2, CV_8UC3; black where no frame looks).
  [[nodiscard]] cv::Mat blend(const std::vector<WarpedFrame>& frames,
                              const std::vector<std::array<double, 3>>& gains, int width) const;

 private:
  int bands_;
};

}  // namespace scorpion::vehicle::photosphere
