#include "vehicle/manipulator/hw/SysfsPwm.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>

#include "vehicle/manipulator/hw/SysfsFile.hpp"

namespace scorpion::vehicle::manipulator::hw {
namespace {

bool is_dir(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

SysfsPwm::SysfsPwm(std::string chip_dir, int channel, std::int64_t period_ns)
    : chip_dir_(std::move(chip_dir)),
      dir_(chip_dir_ + "/pwm" + std::to_string(channel)),
      channel_(channel),
      period_ns_(period_ns) {}

SysfsPwm::~SysfsPwm() {
  if (!open_) return;
  // Leave the motor unpowered: duty 0, then disabled.
  (void)write_sysfs(dir_ + "/duty_cycle", "0");
  (void)write_sysfs(dir_ + "/enable", "0");
}

std::error_code SysfsPwm::open() {
  if (!is_dir(chip_dir_)) return std::make_error_code(std::errc::no_such_device);
  if (!is_dir(dir_)) {
    if (auto ec = write_sysfs(chip_dir_ + "/export", std::to_string(channel_))) return ec;
    if (!is_dir(dir_)) return std::make_error_code(std::errc::no_such_device);
  }
  // Duty 0 before the period, since the kernel refuses a period shorter than the duty.
  if (auto ec = write_sysfs(dir_ + "/duty_cycle", "0")) return ec;
  if (auto ec = write_sysfs(dir_ + "/period", std::to_string(period_ns_))) return ec;
  open_ = true;
  return {};
}

std::error_code SysfsPwm::set_duty(double fraction) {
  if (!open_) return std::make_error_code(std::errc::bad_file_descriptor);
  if (!std::isfinite(fraction)) fraction = 0;
  const auto ns = static_cast<std::int64_t>(
      std::lround(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(period_ns_)));
  if (auto ec = write_sysfs(dir_ + "/duty_cycle", std::to_string(ns))) return ec;
  if (!enabled_) {
    if (auto ec = write_sysfs(dir_ + "/enable", "1")) return ec;
    enabled_ = true;
  }
  return {};
}

std::string SysfsPwm::describe() const {
  return dir_;
}

}  // namespace scorpion::vehicle::manipulator::hw
