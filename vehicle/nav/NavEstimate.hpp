#pragma once

#include <array>
#include <cstdint>

namespace scorpion::vehicle::nav {

// What the navigation estimator knows at one instant (plain data). Horizontal position is
// dead-reckoned and corrected by fixes; z is the depth sensor's.
struct NavEstimate {
  std::int64_t t_mono_ns = 0;
  bool position_valid = false;           // a position source is alive and the estimate is usable
  std::array<double, 3> position_ned{};  // m
  double horizontal_sigma_m = 0;         // 1-sigma uncertainty of north and of east
  bool velocity_valid = false;
  std::array<double, 3> velocity_ned{};  // m/s over ground (z from the depth filter)
  std::array<double, 2> current_ne{};    // estimated water current, m/s (north, east)
  double depth_m = 0;                    // filtered depth
  double depth_rate_m_s = 0;             // from the depth sensor, positive down
  std::int64_t dvl_age_ns = -1;          // since the newest DVL measurement was taken
  std::uint32_t usbl_accepted = 0;
  std::uint32_t usbl_rejected = 0;
};

}  // namespace scorpion::vehicle::nav
