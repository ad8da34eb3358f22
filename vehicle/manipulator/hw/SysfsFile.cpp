#include "vehicle/manipulator/hw/SysfsFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace scorpion::vehicle::manipulator::hw {

std::error_code write_sysfs(const std::string& path, const std::string& value) {
  // One write() call per value: sysfs takes an attribute in a single write.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_TRUNC);
  if (fd < 0) return {errno, std::system_category()};
  const auto n = ::write(fd, value.data(), value.size());
  const int err = errno;
  ::close(fd);
  if (n < 0) return {err, std::system_category()};
  if (static_cast<std::size_t>(n) != value.size()) return std::make_error_code(std::errc::io_error);
  return {};
}

std::error_code read_sysfs(const std::string& path, std::string& value) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {errno, std::system_category()};
  char buf[128];
  const auto n = ::read(fd, buf, sizeof buf);
  const int err = errno;
  ::close(fd);
  if (n < 0) return {err, std::system_category()};
  value.assign(buf, static_cast<std::size_t>(n));
  while (!value.empty() && (value.back() == '\n' || value.back() == ' ')) value.pop_back();
  return {};
}

}  // namespace scorpion::vehicle::manipulator::hw
