#include "vehicle/sensors/LinuxI2cDevice.hpp"

#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

namespace scorpion::vehicle::sensors {
namespace {

std::error_code last_error() {
  return {errno, std::system_category()};
}

}  // namespace

LinuxI2cDevice::LinuxI2cDevice(std::string bus_path, std::uint8_t address)
    : path_(std::move(bus_path)), address_(address) {}

LinuxI2cDevice::~LinuxI2cDevice() {
  if (fd_ >= 0) ::close(fd_);
}

std::error_code LinuxI2cDevice::open() {
  if (fd_ >= 0) return {};
  fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) return last_error();
  if (::ioctl(fd_, I2C_SLAVE, static_cast<unsigned long>(address_)) < 0) {
    const auto ec = last_error();
    ::close(fd_);
    fd_ = -1;
    return ec;
  }
  return {};
}

std::error_code LinuxI2cDevice::write(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) return std::make_error_code(std::errc::bad_file_descriptor);
  const auto n = ::write(fd_, bytes.data(), bytes.size());
  if (n < 0) return last_error();
  if (static_cast<std::size_t>(n) != bytes.size()) return std::make_error_code(std::errc::io_error);
  return {};
}

std::error_code LinuxI2cDevice::read(std::span<std::uint8_t> bytes) {
  if (fd_ < 0) return std::make_error_code(std::errc::bad_file_descriptor);
  const auto n = ::read(fd_, bytes.data(), bytes.size());
  if (n < 0) return last_error();
  if (static_cast<std::size_t>(n) != bytes.size()) return std::make_error_code(std::errc::io_error);
  return {};
}

std::string LinuxI2cDevice::describe() const {
  char addr[8];
  std::snprintf(addr, sizeof addr, "0x%02x", address_);
  return path_ + " @" + addr;
}

}  // namespace scorpion::vehicle::sensors
