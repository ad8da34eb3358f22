#pragma once

#include <cstdint>

#include "vehicle/media/capture/FrameSignature.hpp"

namespace scorpion::vehicle::media::capture {

// Decides when a camera that still delivers frames shows a frozen picture. Pure: the caller
// passes the time, the frame count, the newest frame's signature (FrameSignature) and where the
// vehicle is. A picture is frozen when its signature has not changed for freeze_s while frames
// kept coming and either
//   - the vehicle turned by turn_deg or moved by move_m since the picture last changed, and the
//     picture has the texture (min_texture) to show it (a camera that does not follow the
//     vehicle: works for every camera, the noiseless simulator's too; open water cannot tell), or
//   - the camera is a live sensor (static_s > 0) and static_s went by: a sensor's noise changes
//     every frame, so a picture identical for seconds is a hung driver, even on a still vehicle.
// It thaws as soon as the signature changes again.
class FreezeDetector {
 public:
  struct Config {
    double freeze_s = 3.0;
    double turn_deg = 5.0;
    double move_m = 0.3;
    // Grey levels between neighbouring grid samples: the renderer's open water is 0 (its haze
    // only changes with height in the picture), a seabed in view 3 and more, a live sensor's
    // noise alone 1-2.
    double min_texture = 1.5;
    double static_s = 0.0;  // 0: off (a noiseless synthetic camera may legitimately stand still)
  };
  struct Pose {
    double north_m = 0, east_m = 0, down_m = 0;
    double heading_deg = 0;
  };
  enum class Change { kNone, kFroze, kThawed };

  FreezeDetector() : FreezeDetector(Config{}) {}
  explicit FreezeDetector(Config cfg) : cfg_(cfg) {}

  // Called a few times a second; `frames` counts every frame so far.
  Change update(std::int64_t now_ns, std::uint64_t frames, const FrameSignature& picture,
                const Pose& pose);

  [[nodiscard]] bool frozen() const { return frozen_; }
  // How long the picture has not changed (for the alert's text).
  [[nodiscard]] double unchanged_s(std::int64_t now_ns) const {
    return have_ ? static_cast<double>(now_ns - changed_ns_) * 1e-9 : 0.0;
  }
  [[nodiscard]] const Config& config() const { return cfg_; }

 private:
  [[nodiscard]] bool moved(const Pose& p) const;

  Config cfg_;
  bool have_ = false;
  bool frozen_ = false;
  std::uint64_t signature_ = 0;
  std::uint64_t frames_ = 0;
  std::int64_t changed_ns_ = 0;
  Pose anchor_;  // where the vehicle was when the picture last changed
};

}  // namespace scorpion::vehicle::media::capture
