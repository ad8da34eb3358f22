#pragma once

#include <cstdint>
#include <string>

#include "vehicle/manipulator/hw/LinuxIo.hpp"

namespace scorpion::vehicle::manipulator::hw {

// A PWM channel through the kernel's sysfs interface (/sys/class/pwm/pwmchipN/pwmM): exported
// on open, period set once, duty_cycle in nanoseconds per update, enabled after the first duty
// and disabled (duty 0) on close. On the Pi 5 the RP1's PWM0 is pwmchip0 with the
// dtoverlay=pwm-2chan overlay.
class SysfsPwm final : public PwmOutput {
 public:
  SysfsPwm(std::string chip_dir, int channel, std::int64_t period_ns);
  ~SysfsPwm() override;
  SysfsPwm(const SysfsPwm&) = delete;
  SysfsPwm& operator=(const SysfsPwm&) = delete;

  [[nodiscard]] std::error_code open();
  [[nodiscard]] std::error_code set_duty(double fraction) override;
  [[nodiscard]] std::string describe() const override;

 private:
  std::string chip_dir_;
  std::string dir_;
  int channel_;
  std::int64_t period_ns_;
  bool open_ = false;
  bool enabled_ = false;
};

}  // namespace scorpion::vehicle::manipulator::hw
