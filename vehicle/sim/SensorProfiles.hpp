#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vehicle/sim/SensorModel.hpp"

namespace scorpion::vehicle::sim {

// The named sensor fits of the simulated vehicle (table in docs/architecture.md):
//   dvl   depth, gyro, attitude and a DVL: dead reckoning, no absolute position;
//   usbl  the same plus a USBL (a real vehicle with a USBL carries a DVL too, since 2 Hz fixes
//         0.5 s late cannot hold a station on their own);
//   visual depth, gyro, attitude and the down-looking camera's visual odometry, no DVL: station
//         keeping over a textured seabed within a few metres;
//   none  depth, gyro and attitude only: no position source at all.
// Throws std::invalid_argument naming the profile and listing the known ones.
SensorConfig sensor_profile(const std::string& name, std::uint64_t seed);
std::vector<std::string> sensor_profile_names();

}  // namespace scorpion::vehicle::sim
