#pragma once

#include <array>
#include <cstdint>

namespace scorpion::vehicle::core {

inline constexpr int kMaxThrusters = 12;
// Room for the actuators beyond thrusters (fixed-size, so commands and states stay plain data
// that crosses threads without the heap): an arm's joints and gripper, lights, camera tilt.
inline constexpr int kMaxManipulatorMotors = 6;
inline constexpr int kMaxLights = 4;
inline constexpr int kMaxServos = 4;

// The actuators beyond thrusters, each group in the backend's output order with its count
// (BackendCapabilities says how many there are). In a command: what is wanted; in a state:
// what they do now.
struct ActuatorGroups {
  // Manipulator motors: -1..1 of each motor's full speed (sign = direction), 0 = stopped.
  int manipulator_count = 0;
  std::array<double, kMaxManipulatorMotors> manipulator_effort{};
  // Lights: 0 (off) to 1 (full brightness).
  int light_count = 0;
  std::array<double, kMaxLights> light_level{};
  // Servos (camera tilt, a latch): -1..1 of each servo's travel, 0 = centre.
  int servo_count = 0;
  std::array<double, kMaxServos> servo_position{};
};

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
  // Visual odometry over the seabed (the down-looking camera): the horizontal position (north,
  // east) of the vehicle in the odometry's own frame (its origin is where it started), stamped
  // with when the frame was exposed. visual_valid: the newest frame was trusted;
  // visual_low_texture: the newest frame showed too little seabed texture to track.
  std::array<double, 2> visual_position_ne{};
  bool visual_valid = false;
  bool visual_low_texture = false;
  std::int64_t visual_t_mono_ns = 0;
  std::array<double, 3> rates_body{};  // p, q, r in rad/s
  double depth_m = 0;                  // positive down, from the depth sensor
  double internal_pressure_pa = 101325;
  double internal_temperature_c = 20;
  double internal_humidity_pct = -1;  // relative humidity in the hull; < 0: no such sensor
  double bus_voltage_v = 0;
  double bus_current_a = 0;
  bool leak = false;
  int thruster_count = 0;
  std::array<double, kMaxThrusters> thrust_n{};  // thrust each thruster delivers now
  // The other actuator groups as they are now (a backend without them reports 0 of each).
  ActuatorGroups groups{};
};

// What the control loop asks of the backend in one cycle, by the backend's capabilities:
// per-thruster outputs (we allocate: thrust_n and pwm_us) or a per-axis effort (the autopilot
// allocates, as ArduSub mixes MANUAL_CONTROL: effort). The other groups ride along either way.
struct ActuatorCommand {
  std::int64_t t_mono_ns = 0;
  bool neutral = true;  // true: every output at its neutral value, whatever the fields say
  // A pilot's input is live (not stale), armed or not. An autopilot backend speaks as the
  // ground station only then, so the autopilot's own failsafes see the pilot go.
  bool pilot_live = false;
  int thruster_count = 0;
  // Per-thruster: the hull thrust each thruster is to deliver (N, layout order) and the ESC
  // pulse that gives it through the T200 table (us, 1500 = stopped).
  std::array<double, kMaxThrusters> thrust_n{};
  std::array<double, kMaxThrusters> pwm_us{};
  // Per-axis: the controllers' wrench X Y Z (force) K M N (moment), each divided by what the
  // thrusters can give on that axis (AllocationStage::axis_capacity) and clamped to [-1, 1].
  std::array<double, 6> effort{};
  ActuatorGroups groups{};  // the other actuators, wanted
};

}  // namespace scorpion::vehicle::core
