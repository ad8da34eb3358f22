#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vehicle/media/capture/CameraConfig.hpp"

namespace scorpion::server::video {

// The `cameras` section of the configuration: {"<id>": {"kind": "test", "width": 640, ...}}.
// The cameras listed replace the defaults ({} = no cameras). Throws std::runtime_error naming
// the origin, the camera, the field and what is allowed.
std::vector<vehicle::media::capture::CameraConfig> cameras_from_json(const nlohmann::json& j,
                                                                     const std::string& origin);
nlohmann::json camera_config_json(const vehicle::media::capture::CameraConfig& c);
nlohmann::json intrinsics_json(const vehicle::image::CameraIntrinsics& in,
                               const std::string& source = "configured");
// The keys of one camera, for --help-config.
std::string camera_keys_reference();

}  // namespace scorpion::server::video
