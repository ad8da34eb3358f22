#pragma once

#include <chrono>

#include "server/Net.hpp"
#include "server/janus/HttpUrl.hpp"
#include "server/janus/JanusTransport.hpp"

namespace scorpion::server::janus {

// JanusTransport over plain HTTP/1.1 with Beast, on a private io_context so that each request
// has a hard time limit (connect, write and read together) and never touches the server's
// network thread. A new connection per request: a few requests a second at most.
class JanusHttpTransport : public JanusTransport {
 public:
  JanusHttpTransport(HttpUrl base, std::chrono::milliseconds timeout);
  Result post(const std::string& path, const nlohmann::json& body) override;
  [[nodiscard]] std::string where() const override { return base_.text(); }

 private:
  HttpUrl base_;
  std::chrono::milliseconds timeout_;
  net::io_context ioc_;
};

}  // namespace scorpion::server::janus
