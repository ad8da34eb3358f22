#include "vehicle/manipulator/hw/GpiodOutput.hpp"

#include <gpiod.h>

#include <cerrno>

namespace scorpion::vehicle::manipulator::hw {
namespace {

std::error_code last_error(int fallback) {
  return {errno != 0 ? errno : fallback, std::system_category()};
}

}  // namespace

GpiodOutput::GpiodOutput(std::string chip, unsigned offset)
    : chip_name_(std::move(chip)), offset_(offset) {}

GpiodOutput::~GpiodOutput() {
  if (line_ != nullptr) {
    gpiod_line_set_value(line_, 0);
    gpiod_line_release(line_);
  }
  if (chip_ != nullptr) gpiod_chip_close(chip_);
}

std::error_code GpiodOutput::open() {
  if (line_ != nullptr) return {};
  errno = 0;
  chip_ = gpiod_chip_open_lookup(chip_name_.c_str());
  if (chip_ == nullptr) return last_error(ENODEV);
  line_ = gpiod_chip_get_line(chip_, offset_);
  if (line_ == nullptr || gpiod_line_request_output(line_, "scorpiond", 0) != 0) {
    const auto ec = last_error(EINVAL);
    line_ = nullptr;
    gpiod_chip_close(chip_);
    chip_ = nullptr;
    return ec;
  }
  return {};
}

std::error_code GpiodOutput::set(bool high) {
  if (line_ == nullptr) return std::make_error_code(std::errc::bad_file_descriptor);
  if (gpiod_line_set_value(line_, high ? 1 : 0) != 0) return last_error(EIO);
  return {};
}

std::string GpiodOutput::describe() const {
  return chip_name_ + " line " + std::to_string(offset_);
}

}  // namespace scorpion::vehicle::manipulator::hw
