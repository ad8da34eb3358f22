#pragma once

#include <cstdint>

#include "vehicle/image/I420View.hpp"

namespace scorpion::vehicle::media::capture {

// A cheap fingerprint of a frame's picture: a hash of the luma on a 32 x 18 grid, and how much
// the picture varies on that grid (the mean absolute difference of neighbouring samples, in grey
// levels). A live sensor's noise changes the hash on every frame; a camera that hangs and
// repeats its last buffer does not. Read before anything is drawn into the frame (the time
// stamp), so the drawing never hides a freeze.
class FrameSignature {
 public:
  static constexpr int kCols = 32;
  static constexpr int kRows = 18;

  std::uint64_t hash = 0;
  // Near 0 for open water or a lens cap: such a picture cannot show that the vehicle moved.
  double texture = 0;

  [[nodiscard]] static FrameSignature of(const image::I420View& frame);
};

}  // namespace scorpion::vehicle::media::capture
