#include "vehicle/sim/faults/FaultKind.hpp"

#include <string>

namespace scorpion::vehicle::sim::faults {

namespace {

using K = FaultKind;
using S = FaultScope;

constexpr FaultParam kNone{};

const std::array<FaultInfo, kFaultCount> kCatalogue{{
    {K::kLeak,
     "leak",
     S::kVehicle,
     "water enters the hull: the sealed tube's pressure and humidity climb and the leak probe "
     "reads wet once the water reaches it (debounced like the real one)",
     {FaultParam{"pressure_rise_pa_per_s", "Pa/s", 1, 5000, 150, false},
      FaultParam{"probe_delay_s", "s", 0, 60, 1, false}}},
    {K::kDepthFrozen,
     "depth_frozen",
     S::kVehicle,
     "the depth sensor keeps reporting its last reading",
     {kNone, kNone}},
    {K::kDepthNoisy,
     "depth_noisy",
     S::kVehicle,
     "the depth sensor's noise grows (a fouled port, a bad cable)",
     {FaultParam{"sigma_m", "m", 0.01, 5, 0.3, false}, kNone}},
    {K::kImuDrift,
     "imu_drift",
     S::kVehicle,
     "the AHRS heading drifts away from the truth while the gyro stays right (magnetic "
     "interference)",
     {FaultParam{"rate_deg_per_min", "deg/min", -600, 600, 30, false}, kNone}},
    {K::kDvlDropout,
     "dvl_dropout",
     S::kVehicle,
     "the DVL loses bottom lock and reports nothing",
     {kNone, kNone}},
    {K::kUsblDropout, "usbl_dropout", S::kVehicle, "the USBL link goes silent", {kNone, kNone}},
    {K::kThrusterFailure,
     "thruster_failure",
     S::kVehicle,
     "a thruster dies (flooded motor, cut wire): it delivers nothing",
     {FaultParam{"thruster", "index", 0, 11, 0, true}, kNone}},
    {K::kThrusterReduced,
     "thruster_reduced",
     S::kVehicle,
     "a thruster delivers only part of its thrust (fouled or damaged propeller)",
     {FaultParam{"thruster", "index", 0, 11, 0, true},
      FaultParam{"fraction", "of normal thrust", 0, 1, 0.4, false}}},
    {K::kVoltageSag,
     "voltage_sag",
     S::kVehicle,
     "the supply voltage drops (a converter failing, a long tether under load)",
     {FaultParam{"sag_v", "V", 0.1, 6, 2, false}, kNone}},
    {K::kOverCurrent,
     "over_current",
     S::kVehicle,
     "an extra load draws current from the bus (a short, water on a connector)",
     {FaultParam{"extra_a", "A", 1, 100, 25, false}, kNone}},
    {K::kHullHeating,
     "hull_heating",
     S::kVehicle,
     "the electronics tube heats up (a converter failing, no water flow)",
     {FaultParam{"rate_c_per_min", "degC/min", 0.1, 120, 20, false}, kNone}},
    {K::kCameraFrozen,
     "camera_frozen",
     S::kCamera,
     "a camera keeps sending its last picture",
     {kNone, kNone}},
    {K::kCameraLost,
     "camera_lost",
     S::kCamera,
     "a camera stops sending frames (unplugged, crashed)",
     {kNone, kNone}},
    {K::kTetherDrop,
     "tether_drop",
     S::kTether,
     "the tether's data link drops: every console's socket is cut and new ones are refused "
     "until it comes back by itself (REST stays up so the instructor can end it sooner)",
     {FaultParam{"duration_s", "s", 1, 600, 10, false}, kNone}},
    {K::kTetherDelay,
     "tether_delay",
     S::kTether,
     "the tether's data link degrades: everything the server sends the consoles is delayed",
     {FaultParam{"delay_ms", "ms", 1, 5000, 300, false}, kNone}},
}};

}  // namespace

const std::array<FaultInfo, kFaultCount>& fault_catalogue() {
  return kCatalogue;
}

const FaultInfo& fault_info(FaultKind k) {
  return kCatalogue[static_cast<std::size_t>(index(k))];
}

std::optional<FaultKind> fault_from_string(std::string_view name) {
  for (const auto& f : kCatalogue) {
    if (f.name == name) return f.kind;
  }
  return std::nullopt;
}

std::string_view to_string(FaultKind k) {
  return fault_info(k).name;
}

std::string_view to_string(FaultScope s) {
  switch (s) {
    case FaultScope::kVehicle:
      return "vehicle";
    case FaultScope::kCamera:
      return "camera";
    case FaultScope::kTether:
      return "tether";
  }
  return "vehicle";
}

std::string_view fault_names() {
  static const std::string names = [] {
    std::string s;
    for (const auto& f : kCatalogue) s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
  }();
  return names;
}

}  // namespace scorpion::vehicle::sim::faults
