#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace scorpion::server::janus {

// How JanusMountpoints reaches Janus: one JSON POST to a path under the API's base path
// ("" for the base, "/<session>", "/<session>/<handle>"). Blocking; called from one thread.
// The seam lets the tests play Janus without a network.
class JanusTransport {
 public:
  struct Result {
    bool ok = false;    // an HTTP 200 with a body arrived
    std::string body;   // the reply's body when ok
    std::string error;  // why not (refused, timed out, HTTP status) when !ok
  };
  virtual ~JanusTransport() = default;
  virtual Result post(const std::string& path, const nlohmann::json& body) = 0;
  // The address it talks to, for messages ("http://10.0.0.2:8088/janus").
  [[nodiscard]] virtual std::string where() const = 0;
};

}  // namespace scorpion::server::janus
