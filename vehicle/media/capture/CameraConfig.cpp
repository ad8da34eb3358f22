#include "vehicle/media/capture/CameraConfig.hpp"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include "vehicle/image/LensPresets.hpp"

namespace scorpion::vehicle::media::capture {

image::CameraIntrinsics CameraConfig::intrinsics() const {
  return image::CameraIntrinsics::from_fov(width, height, hfov_deg, distortion);
}

std::vector<std::string> CameraConfig::problems() const {
  std::vector<std::string> p;
  const std::string at = "camera '" + id + "': ";
  bool id_ok = !id.empty() && id.size() <= 32;
  for (const char c : id) {
    id_ok = id_ok && (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-');
  }
  if (!id_ok) p.push_back(at + "id must be 1-32 letters, digits, '_' or '-' (it names URLs)");
  // Even sizes: I420 halves both dimensions for the chroma planes.
  if (width < 16 || width > 3840 || width % 2 != 0)
    p.push_back(at + "width must be an even number from 16 to 3840");
  if (height < 16 || height > 2160 || height % 2 != 0)
    p.push_back(at + "height must be an even number from 16 to 2160");
  if (fps < 1 || fps > 120) p.push_back(at + "fps must be from 1 to 120");
  if (!(hfov_deg > 1 && hfov_deg < 179)) p.push_back(at + "hfov_deg must be from 1 to 179");
  for (const double c : distortion) {
    if (!std::isfinite(c) || std::abs(c) > 10) {
      p.push_back(at + "distortion must be 5 numbers [k1, k2, p1, p2, k3], each within +-10");
      break;
    }
  }
  if (p.empty()) {
    try {
      (void)intrinsics();
    } catch (const std::invalid_argument& e) {
      p.push_back(at + "hfov_deg with distortion: " + e.what());
    }
  }
  if (jpeg_quality < 1 || jpeg_quality > 100) p.push_back(at + "jpeg_quality must be 1-100");
  switch (kind) {
    case CameraKind::kV4l2:
      if (device.empty()) p.push_back(at + "kind v4l2 needs 'device', e.g. /dev/video0");
      if (v4l2_format != "mjpeg" && v4l2_format != "raw")
        p.push_back(at + "v4l2_format must be mjpeg or raw");
      break;
    case CameraKind::kFile:
      if (uri.empty()) p.push_back(at + "kind file needs 'uri', the path of a recording");
      break;
    case CameraKind::kRtsp:
      if (uri.rfind("rtsp://", 0) != 0)
        p.push_back(at + "kind rtsp needs 'uri' starting with rtsp://");
      break;
    case CameraKind::kRtp: {
      bool digits = !uri.empty() && uri.size() <= 5;
      for (const char c : uri) digits = digits && std::isdigit(static_cast<unsigned char>(c)) != 0;
      if (!digits || std::stoi(uri) < 1 || std::stoi(uri) > 65535)
        p.push_back(at + "kind rtp needs 'uri', the UDP port (1-65535) the H.264 RTP arrives on");
      break;
    }
    case CameraKind::kSynthetic:
    case CameraKind::kTest:
    case CameraKind::kLibcamera:
      break;
  }
  return p;
}

std::vector<CameraConfig> default_cameras() {
  CameraConfig front;
  front.id = "front";
  front.hfov_deg = 66;
  front.distortion = image::LensPresets::pi_camera3_flat_port();
  CameraConfig wide = front;
  wide.id = "wide";
  wide.hfov_deg = 102;
  wide.distortion = image::LensPresets::pi_camera3_wide_flat_port();
  return {front, wide};
}

}  // namespace scorpion::vehicle::media::capture
