#include "server/video/CameraJson.hpp"

namespace scorpion::server::video {

using nlohmann::json;
using vehicle::media::capture::CameraConfig;
using vehicle::media::capture::CameraKind;

std::vector<CameraConfig> cameras_from_json(const json& j, const std::string& origin) {
  if (!j.is_object()) {
    throw std::runtime_error(origin +
                             ": key 'cameras' must be an object of cameras by id, e.g. "
                             "{\"front\": {\"kind\": \"test\"}}");
  }
  std::vector<CameraConfig> out;
  for (const auto& [id, body] : j.items()) {
    const std::string at = origin + ": camera 'cameras." + id + "'";
    if (!body.is_object()) throw std::runtime_error(at + " must be an object of settings");
    CameraConfig c;
    c.id = id;
    // The defaults of a known camera keep its fields of view (front 66x41, wide 102x67).
    for (const auto& d : vehicle::media::capture::default_cameras()) {
      if (d.id == id) c = d;
    }
    // Named references, not a structured binding: clang before 16 cannot capture a binding.
    for (const auto& item : body.items()) {
      const std::string& key = item.key();
      const json& v = item.value();
      const std::string field = at + " key '" + key + "' has value " + v.dump() + ": ";
      auto str = [&](std::string& dst) {
        if (!v.is_string()) throw std::runtime_error(field + "must be a string");
        dst = v.get<std::string>();
      };
      auto integer = [&](int& dst) {
        if (!v.is_number_integer()) throw std::runtime_error(field + "must be an integer");
        dst = v.get<int>();
      };
      auto number = [&](double& dst) {
        if (!v.is_number()) throw std::runtime_error(field + "must be a number");
        dst = v.get<double>();
      };
      if (key == "kind") {
        if (!v.is_string() ||
            !vehicle::media::capture::camera_kind_from_string(v.get<std::string>()))
          throw std::runtime_error(
              field + "allowed: " + std::string(vehicle::media::capture::camera_kind_names()));
        c.kind = *vehicle::media::capture::camera_kind_from_string(v.get<std::string>());
      } else if (key == "device") {
        str(c.device);
      } else if (key == "uri") {
        str(c.uri);
      } else if (key == "v4l2_format") {
        str(c.v4l2_format);
      } else if (key == "pattern") {
        str(c.pattern);
      } else if (key == "width") {
        integer(c.width);
      } else if (key == "height") {
        integer(c.height);
      } else if (key == "fps") {
        integer(c.fps);
      } else if (key == "jpeg_quality") {
        integer(c.jpeg_quality);
      } else if (key == "hfov_deg") {
        number(c.hfov_deg);
      } else if (key == "vfov_deg") {
        throw std::runtime_error(field +
                                 "no longer set: pixels are square, so the vertical field of view "
                                 "follows from hfov_deg and the size; remove the key");
      } else if (key == "distortion") {
        if (!v.is_array() || v.size() != 5)
          throw std::runtime_error(field + "must be 5 numbers [k1, k2, p1, p2, k3]");
        for (std::size_t i = 0; i < 5; ++i) {
          if (!v[i].is_number())
            throw std::runtime_error(field + "must be 5 numbers [k1, k2, p1, p2, k3]");
          c.distortion[i] = v[i].get<double>();
        }
      } else {
        throw std::runtime_error(field + "unknown key (see scorpiond --help-config)");
      }
    }
    if (const auto p = c.problems(); !p.empty())
      throw std::runtime_error(origin + ": " + p.front());
    out.push_back(c);
  }
  return out;
}

json intrinsics_json(const vehicle::image::CameraIntrinsics& in, const std::string& source) {
  return {{"width", in.width},
          {"height", in.height},
          {"fx", in.fx},
          {"fy", in.fy},
          {"cx", in.cx},
          {"cy", in.cy},
          {"hfov_deg", in.hfov_deg()},
          {"vfov_deg", in.vfov_deg()},
          {"distortion", in.distortion},
          {"source", source}};
}

json camera_config_json(const CameraConfig& c) {
  json j = {{"kind", std::string(to_string(c.kind))},
            {"width", c.width},
            {"height", c.height},
            {"fps", c.fps},
            {"hfov_deg", c.hfov_deg},
            {"distortion", c.distortion},
            {"jpeg_quality", c.jpeg_quality}};
  if (!c.device.empty()) j["device"] = c.device;
  if (!c.uri.empty()) j["uri"] = c.uri;
  if (c.kind == CameraKind::kV4l2) j["v4l2_format"] = c.v4l2_format;
  if (c.kind == CameraKind::kTest) j["pattern"] = c.pattern;
  return j;
}

std::string camera_keys_reference() {
  return "      one object per camera id (the URLs are /video/<id>.mjpg); {} = no cameras. Keys:\n"
         "        kind: " +
         std::string(vehicle::media::capture::camera_kind_names()) +
         "\n"
         "        device (v4l2 /dev/videoN; libcamera camera name), uri (file path, rtsp://..., "
         "or the rtp UDP port)\n"
         "        v4l2_format (mjpeg or raw), pattern (test: videotestsrc pattern)\n"
         "        width, height (even, 16-3840 x 16-2160), fps (1-120), hfov_deg "
         "(1-179, through the lens; pixels are square)\n"
         "        distortion ([k1, k2, p1, p2, k3], each within +-10), jpeg_quality (1-100)\n";
}

}  // namespace scorpion::server::video
