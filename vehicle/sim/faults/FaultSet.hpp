#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "vehicle/sim/faults/FaultKind.hpp"

namespace scorpion::vehicle::sim::faults {

// The faults in force now, with their parameters and since when. Plain data (it rides in the
// control loop's snapshot); set() checks the parameters against the catalogue.
struct FaultSet {
  struct Entry {
    bool active = false;
    std::array<double, 2> params{};
    std::int64_t since_mono_ns = 0;
  };
  std::array<Entry, kFaultCount> entries{};

  // Parameters outside the catalogue's range (or a fraction where an index is wanted) -> an
  // explanation naming the parameter; otherwise empty and the fault is in force.
  std::string set(FaultKind k, const std::array<double, 2>& params, std::int64_t now_mono_ns);
  void clear(FaultKind k) { entries[static_cast<std::size_t>(index(k))] = Entry{}; }
  void clear_all() { entries = {}; }
  [[nodiscard]] const Entry& get(FaultKind k) const {
    return entries[static_cast<std::size_t>(index(k))];
  }
  [[nodiscard]] bool active(FaultKind k) const { return get(k).active; }
  [[nodiscard]] double param(FaultKind k, int i) const {
    return get(k).params[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] int count() const;
};

// The parameters a fault gets when a request leaves them out: the catalogue's defaults.
[[nodiscard]] std::array<double, 2> default_params(FaultKind k);
// Checks parameters alone (what FaultSet::set checks), for callers that hold no set.
[[nodiscard]] std::string check_params(FaultKind k, const std::array<double, 2>& params);

}  // namespace scorpion::vehicle::sim::faults
