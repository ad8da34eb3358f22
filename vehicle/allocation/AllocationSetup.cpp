#include "vehicle/allocation/AllocationSetup.hpp"

namespace scorpion::vehicle::allocation {

AllocationSetup AllocationSetup::make(const ThrusterLayout& layout, double supply_volts,
                                      double current_budget_a, PwmMapperConfig pwm) {
  layout.validate();
  T200Table table = T200Table::at_voltage(supply_volts);
  AllocationLimits limits = AllocationLimits::from_layout(layout, table, current_budget_a);
  PwmMapper mapper(table, layout, pwm);
  return {layout, std::move(table), effectiveness_matrix(layout), std::move(limits),
          std::move(mapper)};
}

}  // namespace scorpion::vehicle::allocation
