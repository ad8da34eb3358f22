#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "server/janus/JanusConfig.hpp"

namespace scorpion::server::janus {

// The few Janus API requests scorpiond makes (session, streaming-plugin handle, RTP mountpoint
// create/destroy/info) and what their replies mean. Pure: the bodies are JSON, the transport is
// elsewhere. Janus's own error codes of the streaming plugin are kept where they matter.
class JanusApi {
 public:
  static constexpr int kNoSuchMountpoint = 455;
  static constexpr int kMountpointExists = 456;

  struct Reply {
    bool ok = false;
    int error_code = 0;     // Janus's or the plugin's code when !ok
    std::string error;      // its reason, when !ok
    std::uint64_t id = 0;   // data.id of a create/attach
    nlohmann::json plugin;  // plugindata.data of a plugin message
  };

  static nlohmann::json create_session(const std::string& transaction);
  static nlohmann::json attach_streaming(const std::string& transaction);
  static nlohmann::json destroy_session(const std::string& transaction);
  // An RTP mountpoint for one camera: H.264, pt 96, profile-level-id=42e01f, packetization-mode=1.
  static nlohmann::json create_mountpoint(const std::string& transaction,
                                          const JanusConfig::Camera& camera,
                                          const std::string& admin_key);
  static nlohmann::json destroy_mountpoint(const std::string& transaction, std::uint64_t id,
                                           const std::string& admin_key);
  static nlohmann::json mountpoint_info(const std::string& transaction, std::uint64_t id);

  // Reads a reply (a top-level error, or a plugin's error_code inside plugindata).
  static Reply parse(const std::string& body);
  // Viewers and the age of the last RTP packet Janus received (ms, -1 when none yet) from an
  // info reply's plugin data.
  static int viewers(const nlohmann::json& plugin);
  static double media_age_ms(const nlohmann::json& plugin);
};

}  // namespace scorpion::server::janus
