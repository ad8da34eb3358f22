#include "server/janus/JanusConfig.hpp"

#include <set>
#include <stdexcept>

#include "server/janus/HttpUrl.hpp"

namespace scorpion::server::janus {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& key, const json& v,
                       const std::string& why) {
  throw std::runtime_error(origin + ": key '" + key + "' has value " + v.dump() + ": " + why);
}

std::string url_key(const json& v, const std::string& origin, const std::string& key) {
  if (!v.is_string()) fail(origin, key, v, "must be a string (http://host:port/janus)");
  const std::string s = v.get<std::string>();
  std::string why;
  if (!s.empty() && !HttpUrl::parse(s, why)) fail(origin, key, v, why);
  return s;
}

std::string string_key(const json& v, const std::string& origin, const std::string& key) {
  if (!v.is_string()) fail(origin, key, v, "must be a string");
  return v.get<std::string>();
}

double seconds_key(const json& v, const std::string& origin, const std::string& key, double lo,
                   double hi) {
  if (!v.is_number() || v.get<double>() < lo || v.get<double>() > hi) {
    fail(origin, key, v,
         "must be a number of seconds from " + json(lo).dump() + " to " + json(hi).dump());
  }
  return v.get<double>();
}

std::vector<JanusConfig::Camera> cameras_key(const json& v, const std::string& origin) {
  if (!v.is_object()) {
    fail(origin, "janus.cameras", v,
         "must be an object of cameras by id, e.g. {\"front\": {\"port\": 5004, "
         "\"mountpoint_id\": 1}}");
  }
  std::vector<JanusConfig::Camera> out;
  std::set<int> ports;
  std::set<std::uint64_t> ids;
  for (const auto& [id, body] : v.items()) {
    const std::string base = "janus.cameras." + id;
    if (!body.is_object())
      fail(origin, base, body, "must be an object {port, mountpoint_id, rtcp_port}");
    JanusConfig::Camera c;
    c.id = id;
    bool rtcp_given = false;
    for (const auto& [name, value] : body.items()) {
      const std::string key = base + "." + name;
      if (name == "port") {
        if (!value.is_number_integer() || value.get<long long>() < 1 ||
            value.get<long long>() > 65535) {
          fail(origin, key, value, "must be a UDP port from 1 to 65535");
        }
        c.port = value.get<int>();
      } else if (name == "mountpoint_id") {
        if (!value.is_number_integer() || value.get<long long>() < 1) {
          fail(origin, key, value, "must be a positive integer (the streaming plugin's id)");
        }
        c.mountpoint = value.get<std::uint64_t>();
      } else if (name == "rtcp_port") {
        if (!value.is_number_integer() || value.get<long long>() < 0 ||
            value.get<long long>() > 65535) {
          fail(origin, key, value,
               "must be a UDP port from 1 to 65535, or 0 for no keyframe requests from Janus");
        }
        c.rtcp_port = value.get<int>();
        rtcp_given = true;
      } else {
        fail(origin, key, value, "unknown key; allowed: port, mountpoint_id, rtcp_port");
      }
    }
    if (!rtcp_given && c.port > 0 && c.port < 65535) c.rtcp_port = c.port + 1;
    if (c.port == 0) fail(origin, base + ".port", body, "is missing: the mountpoint's RTP port");
    if (c.mountpoint == 0) {
      fail(origin, base + ".mountpoint_id", body, "is missing: the mountpoint's id in Janus");
    }
    if (!ports.insert(c.port).second) {
      fail(origin, base + ".port", c.port,
           "is used by another camera (its port or its rtcp_port, by default port + 1); give "
           "each camera its own ports, e.g. 5004, 5006, 5008");
    }
    if (c.rtcp_port != 0 && !ports.insert(c.rtcp_port).second) {
      fail(origin, base + ".rtcp_port", c.rtcp_port,
           std::string(rtcp_given ? "" : "(port + 1, the default) ") +
               "is used by another camera or is this camera's port; give each its own ports, "
               "e.g. 5004, 5006, 5008 (or rtcp_port 0: no keyframe requests from Janus)");
    }
    if (!ids.insert(c.mountpoint).second) {
      fail(origin, base + ".mountpoint_id", c.mountpoint,
           "is used by another camera; give each its own mountpoint");
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

void apply_janus_section(const json& body, JanusConfig& cfg, const std::string& origin) {
  if (!body.is_object()) fail(origin, "janus", body, "a section must be an object of keys");
  for (const auto& [name, value] : body.items()) {
    const std::string key = "janus." + name;
    if (name == "url") {
      cfg.url = url_key(value, origin, key);
    } else if (name == "public_url") {
      cfg.public_url = url_key(value, origin, key);
    } else if (name == "rtp_host") {
      cfg.rtp_host = string_key(value, origin, key);
    } else if (name == "admin_key") {
      cfg.admin_key = string_key(value, origin, key);
    } else if (name == "request_timeout_s") {
      cfg.request_timeout_s = seconds_key(value, origin, key, 0.1, 30);
    } else if (name == "retry_max_s") {
      cfg.retry_max_s = seconds_key(value, origin, key, 0.5, 600);
    } else if (name == "cameras") {
      cfg.cameras = cameras_key(value, origin);
    } else {
      fail(origin, key, value, "unknown key (see scorpiond --help-config)");
    }
  }
  if (cfg.configured() && cfg.cameras.empty()) {
    fail(origin, "janus.cameras", json::object(),
         "is empty while janus.url is set: name the cameras to push, e.g. {\"front\": "
         "{\"port\": 5004, \"mountpoint_id\": 1}}");
  }
}

json janus_section_json(const JanusConfig& cfg) {
  json cams = json::object();
  for (const auto& c : cfg.cameras) {
    cams[c.id] = {{"port", c.port}, {"mountpoint_id", c.mountpoint}, {"rtcp_port", c.rtcp_port}};
  }
  // The admin key is a secret: GET /config says whether one is set, never what it is.
  return {{"url", cfg.url},
          {"public_url", cfg.public_url},
          {"rtp_host", cfg.rtp_host},
          {"admin_key", cfg.admin_key.empty() ? "" : "(set)"},
          {"request_timeout_s", cfg.request_timeout_s},
          {"retry_max_s", cfg.retry_max_s},
          {"cameras", cams}};
}

std::string janus_keys_reference() {
  return "  janus.url (string, default \"\")\n"
         "      the topside Janus's HTTP API as scorpiond reaches it, e.g. "
         "http://192.168.2.1:8088/janus; empty = no topside server (docs/scale-out.md)\n"
         "  janus.public_url (string, default \"\")\n"
         "      the same API as the consoles reach it; empty = janus.url\n"
         "  janus.rtp_host (string, default \"\")\n"
         "      where the cameras' RTP goes; empty = janus.url's host\n"
         "  janus.admin_key (string, default \"\")\n"
         "      the streaming plugin's admin_key, when its config sets one\n"
         "  janus.request_timeout_s (number, 0.1 to 30, default 2)\n"
         "      one HTTP request to Janus gives up after this long\n"
         "  janus.retry_max_s (number, 0.5 to 600, default 10)\n"
         "      while Janus is unreachable it is tried again after 0.5 s, doubling up to this\n"
         "  janus.cameras (object of cameras by id, each {port, mountpoint_id, rtcp_port}, "
         "default {})\n"
         "      a camera pushed as RTP (H.264, pt 96) to rtp_host:port, served by mountpoint "
         "mountpoint_id; Janus's keyframe requests (PLI/FIR) come back from its rtcp_port "
         "(default port + 1; 0 = none)\n";
}

}  // namespace scorpion::server::janus
