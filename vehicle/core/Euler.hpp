#pragma once

#include <array>

namespace scorpion::vehicle::core {

// ZYX Euler angles (roll, pitch, yaw) in rad from a body->NED quaternion w,x,y,z.
// Only for display and JSON: everything inside works on the quaternion.
std::array<double, 3> euler_zyx_from_quaternion(const std::array<double, 4>& wxyz);
std::array<double, 4> quaternion_from_euler_zyx(double roll, double pitch, double yaw);
// Wraps an angle to (-pi, pi].
double wrap_pi(double a);

}  // namespace scorpion::vehicle::core
