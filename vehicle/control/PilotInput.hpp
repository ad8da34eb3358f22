#pragma once

#include <array>
#include <cstdint>

namespace scorpion::vehicle::control {

// One full gamepad snapshot as the pilot's client sent it (W3C standard mapping).
struct PilotInput {
  static constexpr int kMaxAxes = 16;
  static constexpr int kMaxButtons = 32;

  std::int64_t seq = 0;
  double t_client_ms = 0;
  std::int64_t t_rx_mono_ns = 0;  // when the server received it: staleness is judged on this
  int axis_count = 0;
  int button_count = 0;
  std::array<double, kMaxAxes> axes{};
  std::array<double, kMaxButtons> buttons{};

  [[nodiscard]] double axis(int i) const {
    return i < axis_count ? axes[static_cast<std::size_t>(i)] : 0.0;
  }
  [[nodiscard]] bool pressed(int i) const {
    return i < button_count && buttons[static_cast<std::size_t>(i)] > 0.5;
  }
};

}  // namespace scorpion::vehicle::control
