#include "server/janus/HttpUrl.hpp"

#include <cctype>

namespace scorpion::server::janus {

std::optional<HttpUrl> HttpUrl::parse(const std::string& text, std::string& why) {
  const std::string scheme = "http://";
  if (text.rfind("https://", 0) == 0) {
    why = "https is not supported; use the topside's plain http:// address on the tether";
    return std::nullopt;
  }
  if (text.rfind(scheme, 0) != 0) {
    why = "must start with http:// (e.g. http://192.168.2.1:8088/janus)";
    return std::nullopt;
  }
  const std::string rest = text.substr(scheme.size());
  const auto slash = rest.find('/');
  const std::string authority = rest.substr(0, slash);
  HttpUrl u;
  u.path = slash == std::string::npos ? "/" : rest.substr(slash);
  while (u.path.size() > 1 && u.path.back() == '/') u.path.pop_back();
  const auto colon = authority.rfind(':');
  u.host = authority.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = authority.substr(colon + 1);
    bool digits = !port.empty() && port.size() <= 5;
    for (const char c : port) digits = digits && std::isdigit(static_cast<unsigned char>(c)) != 0;
    const int p = digits ? std::stoi(port) : 0;
    if (p < 1 || p > 65535) {
      why = "the port '" + port + "' must be a number from 1 to 65535";
      return std::nullopt;
    }
    u.port = p;
  }
  if (u.host.empty()) {
    why = "has no host (e.g. http://192.168.2.1:8088/janus)";
    return std::nullopt;
  }
  return u;
}

std::string HttpUrl::text() const {
  return "http://" + host + ":" + std::to_string(port) + path;
}

}  // namespace scorpion::server::janus
