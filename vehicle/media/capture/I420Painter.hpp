#pragma once

#include <array>
#include <string>
#include <vector>

#include "vehicle/image/Detection.hpp"
#include "vehicle/image/I420View.hpp"

namespace scorpion::vehicle::media::capture {

// Burns detections into an I420 frame before the JPEG encode (the `?overlay=1` stream for
// VLC/ffplay, which cannot draw the console's vector overlay). Works on the planes directly:
// no conversion to BGR and back.
class I420Painter {
 public:
  // A colour per class (the console uses the same table), as RGB.
  static std::array<unsigned char, 3> class_rgb(const std::string& cls);
  // What the box says: the class, and its distance when known ("marker_red_T 2.4 m"), as the
  // console's overlay label does.
  static std::string label(const image::Detection& d);
  static void draw(const image::I420View& img, const std::vector<image::Detection>& detections);
};

}  // namespace scorpion::vehicle::media::capture
