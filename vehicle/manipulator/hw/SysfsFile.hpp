#pragma once

#include <string>
#include <system_error>

namespace scorpion::vehicle::manipulator::hw {

// One attribute file of sysfs: written and read whole, errors as the kernel gives them.
[[nodiscard]] std::error_code write_sysfs(const std::string& path, const std::string& value);
[[nodiscard]] std::error_code read_sysfs(const std::string& path, std::string& value);

}  // namespace scorpion::vehicle::manipulator::hw
