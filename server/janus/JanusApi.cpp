#include "server/janus/JanusApi.hpp"

namespace scorpion::server::janus {

using nlohmann::json;

namespace {

json plugin_message(const std::string& transaction, json body) {
  return {{"janus", "message"}, {"transaction", transaction}, {"body", std::move(body)}};
}

}  // namespace

json JanusApi::create_session(const std::string& transaction) {
  return {{"janus", "create"}, {"transaction", transaction}};
}

json JanusApi::attach_streaming(const std::string& transaction) {
  return {{"janus", "attach"}, {"plugin", "janus.plugin.streaming"}, {"transaction", transaction}};
}

json JanusApi::destroy_session(const std::string& transaction) {
  return {{"janus", "destroy"}, {"transaction", transaction}};
}

json JanusApi::create_mountpoint(const std::string& transaction, const JanusConfig::Camera& camera,
                                 const std::string& admin_key) {
  json body = {{"request", "create"},
               {"type", "rtp"},
               {"id", camera.mountpoint},
               {"description", "Scorpion " + camera.id + " camera"},
               {"permanent", false},
               {"media", json::array({{{"type", "video"},
                                       {"mid", "v"},
                                       {"port", camera.port},
                                       {"pt", 96},
                                       {"codec", "h264"},
                                       {"fmtp", "profile-level-id=42e01f;packetization-mode=1"},
                                       // Janus keeps the newest keyframe and starts each new viewer
                                       // on it: a first picture at once, not at the next IDR.
                                       {"bufferkf", true}}})}};
  // Janus sends its viewers' PLI/FIR to whoever last sent to this port (RtcpLink).
  if (camera.rtcp_port > 0) body["media"][0]["rtcpport"] = camera.rtcp_port;
  if (!admin_key.empty()) body["admin_key"] = admin_key;
  return plugin_message(transaction, std::move(body));
}

json JanusApi::destroy_mountpoint(const std::string& transaction, std::uint64_t id,
                                  const std::string& admin_key) {
  json body = {{"request", "destroy"}, {"id", id}, {"permanent", false}};
  if (!admin_key.empty()) body["admin_key"] = admin_key;
  return plugin_message(transaction, std::move(body));
}

json JanusApi::mountpoint_info(const std::string& transaction, std::uint64_t id) {
  return plugin_message(transaction, {{"request", "info"}, {"id", id}});
}

JanusApi::Reply JanusApi::parse(const std::string& body) {
  Reply r;
  const json j = json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("janus")) {
    r.error = "the reply is not Janus API JSON (is the URL Janus's /janus path?)";
    return r;
  }
  const std::string kind = j.value("janus", "");
  if (kind == "error") {
    const json e = j.value("error", json::object());
    r.error_code = e.value("code", 0);
    r.error = e.value("reason", "unknown error");
    return r;
  }
  if (kind != "success" && kind != "ack") {
    r.error = "unexpected Janus reply '" + kind + "'";
    return r;
  }
  if (j.contains("data") && j["data"].is_object()) r.id = j["data"].value("id", std::uint64_t{0});
  if (j.contains("plugindata")) {
    r.plugin = j["plugindata"].value("data", json::object());
    if (r.plugin.contains("error_code")) {
      r.error_code = r.plugin.value("error_code", 0);
      r.error = r.plugin.value("error", "streaming plugin error");
      return r;
    }
  }
  r.ok = true;
  return r;
}

int JanusApi::viewers(const json& plugin) {
  if (!plugin.contains("info") || !plugin["info"].is_object()) return 0;
  return plugin["info"].value("viewers", 0);
}

double JanusApi::media_age_ms(const json& plugin) {
  if (!plugin.contains("info") || !plugin["info"].is_object()) return -1;
  const json media = plugin["info"].value("media", json::array());
  for (const auto& m : media) {
    if (m.is_object() && m.contains("age_ms") && m["age_ms"].is_number())
      return m["age_ms"].get<double>();
  }
  return -1;
}

}  // namespace scorpion::server::janus
