#pragma once

#include <string>
#include <vector>

#include "server/ServerConfig.hpp"

namespace scorpion::server {

struct CommandLine {
  bool help = false;
  bool help_config = false;
  std::string config_file;
};

// Parses scorpiond's arguments over cfg (a --config file is applied first, then the other
// flags, whatever their order). Throws std::runtime_error naming the bad argument.
CommandLine parse_command_line(const std::vector<std::string>& args, ServerConfig& cfg);
std::string usage();

}  // namespace scorpion::server
