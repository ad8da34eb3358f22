#include "vehicle/sim/faults/FaultSet.hpp"

#include <cmath>
#include <sstream>

namespace scorpion::vehicle::sim::faults {

std::array<double, 2> default_params(FaultKind k) {
  const auto& info = fault_info(k);
  return {info.params[0].default_value, info.params[1].default_value};
}

std::string check_params(FaultKind k, const std::array<double, 2>& params) {
  const auto& info = fault_info(k);
  for (std::size_t i = 0; i < info.params.size(); ++i) {
    const FaultParam& p = info.params[i];
    if (p.name.empty()) continue;
    const double v = params[i];
    const bool whole = !p.integer || std::floor(v) == v;
    if (!std::isfinite(v) || v < p.min || v > p.max || !whole) {
      std::ostringstream os;
      os << "fault '" << info.name << "': " << p.name << " must be "
         << (p.integer ? "a whole " : "") << "number from " << p.min << " to " << p.max << " "
         << p.unit;
      return os.str();
    }
  }
  return {};
}

std::string FaultSet::set(FaultKind k, const std::array<double, 2>& params,
                          std::int64_t now_mono_ns) {
  if (std::string why = check_params(k, params); !why.empty()) return why;
  Entry& e = entries[static_cast<std::size_t>(index(k))];
  // Re-injecting with new parameters keeps the original start: the signature goes on.
  if (!e.active) e.since_mono_ns = now_mono_ns;
  e.active = true;
  e.params = params;
  return {};
}

int FaultSet::count() const {
  int n = 0;
  for (const auto& e : entries) n += e.active ? 1 : 0;
  return n;
}

}  // namespace scorpion::vehicle::sim::faults
