#pragma once

#include <memory>

#include "server/ServerConfig.hpp"

namespace scorpion::server {

// scorpiond's life: build the backend, allocation, control loop and server from the
// configuration; run until SIGINT/SIGTERM; then thrusters neutral first, the server shut
// down in order and the io_context drained, and exit 0 (through main's normal return).
class App {
 public:
  explicit App(const ServerConfig& cfg);
  ~App();
  int run();

 private:
  struct Parts;
  ServerConfig cfg_;
  std::unique_ptr<Parts> parts_;
};

}  // namespace scorpion::server
