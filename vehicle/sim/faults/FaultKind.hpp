#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace scorpion::vehicle::sim::faults {

// Every fault the simulator can be given, whether the vehicle (the backend, through the control
// loop) or the server (cameras, the tether) plays it out.
enum class FaultKind {
  kLeak,
  kDepthFrozen,
  kDepthNoisy,
  kImuDrift,
  kDvlDropout,
  kUsblDropout,
  kThrusterFailure,
  kThrusterReduced,
  kVoltageSag,
  kOverCurrent,
  kHullHeating,
  kCameraFrozen,
  kCameraLost,
  kTetherDrop,
  kTetherDelay,
};
inline constexpr int kFaultCount = 15;

// Who plays a fault out: the simulated vehicle, a camera, or the link to the consoles.
enum class FaultScope { kVehicle, kCamera, kTether };

// One numeric parameter of a fault (empty name: none), with its unit and allowed range.
struct FaultParam {
  std::string_view name;
  std::string_view unit;
  double min = 0;
  double max = 0;
  double default_value = 0;
  bool integer = false;
};

// What the instructor picks from: the fault's name (REST path, scenarios), what it does, and
// its parameters.
struct FaultInfo {
  FaultKind kind;
  std::string_view name;
  FaultScope scope;
  std::string_view description;
  std::array<FaultParam, 2> params;
};

[[nodiscard]] const std::array<FaultInfo, kFaultCount>& fault_catalogue();
[[nodiscard]] const FaultInfo& fault_info(FaultKind k);
[[nodiscard]] std::optional<FaultKind> fault_from_string(std::string_view name);
[[nodiscard]] std::string_view to_string(FaultKind k);
[[nodiscard]] std::string_view to_string(FaultScope s);
// Every fault's name, comma-separated, for error messages.
[[nodiscard]] std::string_view fault_names();
[[nodiscard]] constexpr int index(FaultKind k) {
  return static_cast<int>(k);
}

}  // namespace scorpion::vehicle::sim::faults
