#pragma once

#include <memory>

#include "server/ServerConfig.hpp"

namespace scorpion::server {

// scorpiond's life: build the backend, allocation, control loop and server from the
// configuration; run until SIGINT/SIGTERM; then thrusters neutral first, and exit 0.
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
