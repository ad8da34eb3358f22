#include "vehicle/manipulator/hw/IioAnalogInput.hpp"

#include <charconv>

#include "vehicle/manipulator/hw/SysfsFile.hpp"

namespace scorpion::vehicle::manipulator::hw {
namespace {

bool parse(const std::string& s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

}  // namespace

IioAnalogInput::IioAnalogInput(std::string device_dir, int channel)
    : dir_(std::move(device_dir)), channel_(channel) {}

std::error_code IioAnalogInput::read_volts(double& v) {
  const std::string base = dir_ + "/in_voltage" + std::to_string(channel_);
  std::string raw, scale;
  if (auto ec = read_sysfs(base + "_raw", raw)) return ec;
  if (read_sysfs(base + "_scale", scale)) {
    if (auto ec = read_sysfs(dir_ + "/in_voltage_scale", scale)) return ec;
  }
  double r = 0, s = 0;
  if (!parse(raw, r) || !parse(scale, s))
    return std::make_error_code(std::errc::illegal_byte_sequence);
  v = r * s / 1000.0;  // IIO scales are millivolts per count
  return {};
}

std::string IioAnalogInput::describe() const {
  return dir_ + "/in_voltage" + std::to_string(channel_) + "_raw";
}

}  // namespace scorpion::vehicle::manipulator::hw
