#include "vehicle/sim/SensorProfiles.hpp"

#include <stdexcept>

namespace scorpion::vehicle::sim {

std::vector<std::string> sensor_profile_names() {
  return {"dvl", "usbl", "visual", "none"};
}

SensorConfig sensor_profile(const std::string& name, std::uint64_t seed) {
  SensorConfig c;  // the defaults are the project's sensor figures (docs/reference.md)
  c.seed = seed;
  if (name == "dvl") {
    c.dvl = true;
    c.usbl = false;
  } else if (name == "usbl") {
    c.dvl = true;
    c.usbl = true;
  } else if (name == "visual") {
    c.dvl = false;
    c.usbl = false;
    c.visual = true;
  } else if (name == "none") {
    c.dvl = false;
    c.usbl = false;
  } else {
    std::string known;
    for (const auto& n : sensor_profile_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("sensor profile '" + name + "' is unknown; use one of: " + known);
  }
  return c;
}

}  // namespace scorpion::vehicle::sim
