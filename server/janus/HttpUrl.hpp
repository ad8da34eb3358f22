#pragma once

#include <optional>
#include <string>

namespace scorpion::server::janus {

// A plain-HTTP URL taken apart for a client socket: http://host[:port][/path]. Pure.
struct HttpUrl {
  std::string host;
  int port = 80;
  std::string path = "/";  // never empty, no trailing slash unless it is "/"

  // Nothing when text is not such a URL; why says what is wrong (https, no host, bad port).
  static std::optional<HttpUrl> parse(const std::string& text, std::string& why);
  [[nodiscard]] std::string text() const;
};

}  // namespace scorpion::server::janus
