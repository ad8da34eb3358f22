#include "server/CommandLine.hpp"

#include <charconv>
#include <stdexcept>

namespace scorpion::server {

std::string usage() {
  return "Usage: scorpiond [--listen ADDR] [--port N] [--config FILE] [--defaults FILE] [--help]\n"
         "                 [--help-config]\n"
         "\n"
         "Runs the Scorpion ROV server. With no arguments it drives the built-in simulator and\n"
         "serves the console at http://127.0.0.1:8080/.\n"
         "\n"
         "  --listen ADDR   address to listen on (default 127.0.0.1; 0.0.0.0 for every interface)\n"
         "  --port N        HTTP port (default 8080; 0 picks a free port, printed at start)\n"
         "  --config FILE   JSON configuration file (see --help-config for every key)\n"
         "  --defaults FILE JSON applied before --config and never written back (a site's\n"
         "                  own defaults; the test harness turns auth off with it)\n"
         "  --help          this text\n"
         "  --help-config   every configuration key with its range and default\n";
}

CommandLine parse_command_line(const std::vector<std::string>& args, ServerConfig& cfg) {
  CommandLine cl;
  std::string listen, port, defaults;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size())
        throw std::runtime_error("option " + a + " needs a value (see --help)");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      cl.help = true;
    } else if (a == "--help-config") {
      cl.help_config = true;
    } else if (a == "--listen") {
      listen = value();
    } else if (a == "--port") {
      port = value();
    } else if (a == "--config") {
      cl.config_file = value();
    } else if (a == "--defaults") {
      defaults = value();
    } else {
      throw std::runtime_error("unknown argument '" + a + "' (see --help)");
    }
  }
  if (!defaults.empty()) load_config_file(defaults, cfg);
  if (!cl.config_file.empty()) {
    load_config_file(cl.config_file, cfg);
    cfg.config_file = cl.config_file;
  }
  nlohmann::json overrides = nlohmann::json::object();
  if (!listen.empty()) overrides["server"]["listen"] = listen;
  if (!port.empty()) {
    int p = -1;
    const auto [ptr, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
    if (ec != std::errc() || ptr != port.data() + port.size()) {
      throw std::runtime_error("--port: '" + port + "' is not a whole number from 0 to 65535");
    }
    overrides["server"]["port"] = p;
  }
  apply_config_json(overrides, cfg, "command line");
  return cl;
}

}  // namespace scorpion::server
