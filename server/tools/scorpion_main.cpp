// scorpion: the offline command-line tool; the commands live in ScorpionCli.
#include <iostream>

#include "server/tools/ScorpionCli.hpp"

int main(int argc, char** argv) {
  return scorpion::server::tools::run_cli(std::vector<std::string>(argv + 1, argv + argc),
                                          std::cout, std::cerr);
}
