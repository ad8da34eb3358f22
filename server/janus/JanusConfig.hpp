#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace scorpion::server::janus {

// The `janus` config section: the topside Janus that fans the cameras out to many viewers
// (docs/scale-out.md). Configured when url is set; the one place a user configures it (the
// mountpoints are created through Janus's HTTP API from here).
struct JanusConfig {
  struct Camera {
    std::string id;                // a camera of the `cameras` section
    int port = 0;                  // the mountpoint's RTP port on the topside
    std::uint64_t mountpoint = 0;  // the streaming plugin's mountpoint id
    int rtcp_port = 0;             // the mountpoint's RTCP port (keyframe requests); 0 = none
  };
  std::string url;         // Janus's HTTP API as scorpiond reaches it; empty = not configured
  std::string public_url;  // as the consoles reach it; empty = url
  std::string rtp_host;    // where the RTP goes; empty = url's host
  std::string admin_key;   // the streaming plugin's admin_key, when it has one
  double request_timeout_s = 2;
  double retry_max_s = 10;
  std::vector<Camera> cameras;

  [[nodiscard]] bool configured() const { return !url.empty(); }
};

// Applies the section over cfg; throws std::runtime_error naming origin, the key, the value and
// what is allowed (unknown keys too).
void apply_janus_section(const nlohmann::json& body, JanusConfig& cfg, const std::string& origin);
[[nodiscard]] nlohmann::json janus_section_json(const JanusConfig& cfg);
// Lines for scorpiond --help-config.
[[nodiscard]] std::string janus_keys_reference();

}  // namespace scorpion::server::janus
