#pragma once

#include <array>
#include <string>
#include <vector>

#include "vehicle/image/CameraIntrinsics.hpp"
#include "vehicle/media/capture/CameraKind.hpp"

namespace scorpion::vehicle::media::capture {

// One camera as configured (the server's `cameras` section, one object per camera id).
struct CameraConfig {
  std::string id;  // "front", "wide": names the URLs (/video/<id>.mjpg) and the alerts
  CameraKind kind = CameraKind::kSynthetic;
  std::string device;  // v4l2: /dev/videoN; libcamera: camera name (empty = the first)
  std::string uri;     // file: a path; rtsp: rtsp://host/path; rtp: the UDP port as text
  std::string v4l2_format = "mjpeg";  // v4l2: "mjpeg" (passed to MJPEG viewers as is) or "raw"
  std::string pattern = "ball";       // test: videotestsrc pattern
  // test: stamp the capture time (FrameStamp::capture_time(), for the latency pages) instead
  // of the frame number (FrameStamp::seq())
  bool stamp_capture_time = false;
  int width = 640;
  int height = 360;
  int fps = 15;
  // Published intrinsics: the full horizontal field of view through the lens (pixels are
  // square, so the vertical one follows from the size) and the lens's distortion (k1, k2, p1,
  // p2, k3); a calibration file in the data folder replaces both.
  double hfov_deg = 66;
  std::array<double, 5> distortion{};
  int jpeg_quality = 80;  // 1-100

  [[nodiscard]] image::CameraIntrinsics intrinsics() const;
  // Problems with this camera's settings, each naming the field and what is allowed; empty
  // when the camera can be built.
  [[nodiscard]] std::vector<std::string> problems() const;
};

// The two cameras the simulator has out of the box (synthetic front and wide).
[[nodiscard]] std::vector<CameraConfig> default_cameras();

}  // namespace scorpion::vehicle::media::capture
