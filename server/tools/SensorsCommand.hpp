#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace scorpion::server::tools {

// `scorpion sensors`: reads the Pi's own depth (MS5837 Bar02/Bar30) and hull (BMP388/390)
// sensors once over /dev/i2c-N and prints, per device, found / missing / wrong with the reading
// or what to do. `--simulated` runs the same drivers against the simulated chips. Exit 0 when
// every device was found, 3 otherwise, 2 on bad options. args[0] is "sensors".
int sensors_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace scorpion::server::tools
