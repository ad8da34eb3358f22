#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "vehicle/control/ControlMode.hpp"
#include "vehicle/safety/AlertSeverity.hpp"

namespace scorpion::vehicle::control {

// What the control loop tells the network side: a command's answer, an alert, or a change
// of state. Fixed-size text so that raising one never allocates in the loop.
struct ControlEvent {
  enum class Kind { kCommandResult, kAlert, kStateChanged };
  Kind kind = Kind::kStateChanged;
  std::int64_t t_mono_ns = 0;
  std::int64_t t_utc_us = 0;
  std::uint64_t command_id = 0;
  bool ok = true;
  safety::AlertSeverity severity = safety::AlertSeverity::kInfo;
  std::array<char, 32> code{};
  std::array<char, 200> message{};
  // The state right after the event.
  bool armed = false;
  ControlMode mode = ControlMode::kManual;
  bool input_stale = true;
  // kAlert: a condition the health supervisor keeps in force until it clears it (condition),
  // or a one-off event (a pilot lost, a thruster disabled). A condition is raised or re-graded
  // (alert_active) or cleared (!alert_active).
  bool condition = false;
  bool alert_active = true;

  void set_code(std::string_view s) { copy(s, code.data(), code.size()); }
  void set_message(std::string_view s) { copy(s, message.data(), message.size()); }
  [[nodiscard]] std::string_view code_str() const { return code.data(); }
  [[nodiscard]] std::string_view message_str() const { return message.data(); }

 private:
  static void copy(std::string_view s, char* dst, std::size_t cap) {
    const std::size_t n = s.size() < cap - 1 ? s.size() : cap - 1;
    std::memcpy(dst, s.data(), n);
    dst[n] = '\0';
  }
};

}  // namespace scorpion::vehicle::control
