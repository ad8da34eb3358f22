#include "vehicle/media/capture/FreezeDetector.hpp"

#include <cmath>

namespace scorpion::vehicle::media::capture {

bool FreezeDetector::moved(const Pose& p) const {
  double turn = std::fmod(std::abs(p.heading_deg - anchor_.heading_deg), 360.0);
  if (turn > 180.0) turn = 360.0 - turn;
  const double dn = p.north_m - anchor_.north_m, de = p.east_m - anchor_.east_m,
               dd = p.down_m - anchor_.down_m;
  return turn >= cfg_.turn_deg || std::sqrt(dn * dn + de * de + dd * dd) >= cfg_.move_m;
}

FreezeDetector::Change FreezeDetector::update(std::int64_t now_ns, std::uint64_t frames,
                                              const FrameSignature& picture, const Pose& pose) {
  const std::uint64_t signature = picture.hash;
  if (!have_ || signature != signature_) {
    const bool was = frozen_;
    have_ = true;
    signature_ = signature;
    frames_ = frames;
    changed_ns_ = now_ns;
    anchor_ = pose;
    frozen_ = false;
    return was ? Change::kThawed : Change::kNone;
  }
  // No new frame since the last look: a silent camera is the frame watchdog's business.
  const bool flowing = frames != frames_;
  frames_ = frames;
  if (frozen_ || !flowing) return Change::kNone;
  const double unchanged = unchanged_s(now_ns);
  const bool stuck_while_moving =
      unchanged >= cfg_.freeze_s && picture.texture >= cfg_.min_texture && moved(pose);
  const bool stuck_sensor = cfg_.static_s > 0 && unchanged >= cfg_.static_s;
  if (stuck_while_moving || stuck_sensor) {
    frozen_ = true;
    return Change::kFroze;
  }
  return Change::kNone;
}

}  // namespace scorpion::vehicle::media::capture
