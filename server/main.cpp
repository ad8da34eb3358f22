// scorpiond: wiring only. The pieces live in server/ and vehicle/.
#include <iostream>
#include <string>
#include <vector>

#include "server/App.hpp"
#include "server/CommandLine.hpp"

int main(int argc, char** argv) {
  using namespace scorpion::server;
  ServerConfig cfg;
  CommandLine cl;
  try {
    cl = parse_command_line(std::vector<std::string>(argv + 1, argv + argc), cfg);
  } catch (const std::exception& e) {
    std::cerr << "scorpiond: " << e.what() << "\n";
    return 2;
  }
  if (cl.help) {
    std::cout << usage();
    return 0;
  }
  if (cl.help_config) {
    std::cout << config_reference();
    return 0;
  }
  try {
    App app(cfg);
    return app.run();
  } catch (const std::exception& e) {
    std::cerr << "scorpiond: " << e.what() << "\n";
    return 1;
  }
}
