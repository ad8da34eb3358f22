#pragma once

#include <string>

#include "vehicle/manipulator/hw/LinuxIo.hpp"

struct gpiod_chip;
struct gpiod_line;

namespace scorpion::vehicle::manipulator::hw {

// A GPIO output line through libgpiod (the character device /dev/gpiochipN; the sysfs GPIO
// interface is deprecated and gone on the Pi 5's kernel). Requested low on open, set low and
// released on close, so a stopped scorpiond leaves the H-bridge disabled.
class GpiodOutput final : public DigitalOutput {
 public:
  // chip: a name ("gpiochip4"), a path ("/dev/gpiochip4") or a label ("pinctrl-rp1").
  GpiodOutput(std::string chip, unsigned offset);
  ~GpiodOutput() override;
  GpiodOutput(const GpiodOutput&) = delete;
  GpiodOutput& operator=(const GpiodOutput&) = delete;

  [[nodiscard]] std::error_code open();
  [[nodiscard]] std::error_code set(bool high) override;
  [[nodiscard]] std::string describe() const override;

 private:
  std::string chip_name_;
  unsigned offset_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
};

}  // namespace scorpion::vehicle::manipulator::hw
