#pragma once

#include <limits>

#include "vehicle/allocation/AllocationLimits.hpp"
#include "vehicle/allocation/EffectivenessMatrix.hpp"
#include "vehicle/allocation/PwmMapper.hpp"
#include "vehicle/allocation/T200Table.hpp"
#include "vehicle/allocation/ThrusterLayout.hpp"

namespace scorpion::vehicle::allocation {

// What every allocator is built from, for one layout at one thruster supply voltage:
//   auto s = AllocationSetup::make(vectored_6dof_layout(), 12.0, 120.0);
//   BvlsAllocator alloc(s.b, s.mapper, s.limits);
// then each cycle alloc.allocate(tau, s.limits.slewed(last.command_n, rate, dt)).
struct AllocationSetup {
  ThrusterLayout layout;
  T200Table table;
  Effectiveness b;
  AllocationLimits limits;
  PwmMapper mapper;

  // Throws std::invalid_argument naming what failed (layout, voltage, budget, config).
  static AllocationSetup make(const ThrusterLayout& layout, double supply_volts,
                              double current_budget_a = std::numeric_limits<double>::infinity(),
                              PwmMapperConfig pwm = {});
};

}  // namespace scorpion::vehicle::allocation
