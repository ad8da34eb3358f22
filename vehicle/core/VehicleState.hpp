#pragma once

#include <array>
#include <cstdint>

namespace scorpion::vehicle::core {

inline constexpr int kMaxThrusters = 12;

// What the vehicle measured at one instant. Plain data (it crosses threads through
// LatestValue). Frames: world NED, body FRD; SI units; attitude as a quaternion.
struct VehicleState {
  std::int64_t t_mono_ns = 0;  // when the sample was taken, not when it was published
  std::int64_t t_utc_us = 0;
  // Position and velocity as the navigation estimator (vehicle/nav) knows them: a backend
  // leaves them invalid and the control loop fills them in; sensors report below.
  std::array<double, 3> position_ned{};  // m; valid only when position_valid
  bool position_valid = false;
  std::array<double, 4> attitude_wxyz{1, 0, 0, 0};  // rotation body FRD -> world NED
  std::array<double, 3> velocity_body{};            // u, v, w in m/s
  bool velocity_valid = false;
  // DVL: velocity over ground in the body frame, stamped with when it was measured (it
  // arrives later, by the DVL's latency); dvl_valid is false without a DVL or bottom lock.
  std::array<double, 3> dvl_velocity_body{};
  bool dvl_valid = false;
  std::int64_t dvl_t_mono_ns = 0;
  // USBL: a position fix in world NED, stamped with when the vehicle was there.
  std::array<double, 3> usbl_position_ned{};
  bool usbl_valid = false;
  std::int64_t usbl_t_mono_ns = 0;
  std::array<double, 3> rates_body{};  // p, q, r in rad/s
  double depth_m = 0;                  // positive down, from the depth sensor
  double internal_pressure_pa = 101325;
  double internal_temperature_c = 20;
  double bus_voltage_v = 0;
  double bus_current_a = 0;
  bool leak = false;
  int thruster_count = 0;
  std::array<double, kMaxThrusters> thrust_n{};  // thrust each thruster delivers now
};

// What the control loop asks of the backend in one cycle. Either per-thruster thrusts
// (we allocate) or a normalised 6-DoF effort (the autopilot allocates).
struct ActuatorCommand {
  std::int64_t t_mono_ns = 0;
  bool neutral = true;  // true: every output at its neutral value
  int thruster_count = 0;
  std::array<double, kMaxThrusters> thrust_n{};
  std::array<double, 6> effort{};  // X Y Z K M N, each in [-1, 1]
};

}  // namespace scorpion::vehicle::core
