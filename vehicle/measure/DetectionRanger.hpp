#pragma once

#include <map>
#include <string>
#include <vector>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/image/Detection.hpp"
#include "vehicle/measure/SizeRanger.hpp"

namespace scorpion::vehicle::measure {

// Known physical sizes by detection class (metres): what `perception.known_sizes_m` configures.
using KnownSizes = std::map<std::string, double>;

// Gives every detection whose class has a known size its range (distance_m) and one-sigma
// error (distance_sigma_m), so that the overlay, the detections messages and the recording
// all say how far a 0.30 m marker is, whichever detector saw it. A detection with a plate's
// corners (five keypoints: the centre, then the four corners in order, as the simulator's
// truth gives for its markers) is ranged from them; any other from its box. A class without a
// size keeps what its detector said (0: unknown).
class DetectionRanger {
 public:
  DetectionRanger(const image::CameraIntrinsics& k, KnownSizes sizes,
                  const SizeRanger::Config& config = {});

  // The frame the boxes refer to may be another resolution of the camera's (the model is
  // scaled to it). A detection that cannot be ranged (a box clipped on both axes) gets 0.
  void annotate(std::vector<image::Detection>& detections, int frame_width, int frame_height);

  [[nodiscard]] const KnownSizes& sizes() const { return sizes_; }

 private:
  image::CameraIntrinsics k_;
  KnownSizes sizes_;
  SizeRanger::Config config_;
  SizeRanger ranger_;
};

}  // namespace scorpion::vehicle::measure
