#include "vehicle/control/AllocationStage.hpp"

namespace scorpion::vehicle::control {

AllocationStage::AllocationStage(const allocation::ThrusterLayout& layout, const Config& cfg)
    : cfg_(cfg),
      setup_(allocation::AllocationSetup::make(layout, cfg.bus_voltage_v, cfg.current_budget_a)),
      allocator_(setup_.b, setup_.mapper, setup_.limits),
      capacity_(setup_.limits.axis_capacity(setup_.b)) {
  last_.thrust_n = allocation::ThrustVector::Zero(layout.size());
  last_.command_n = allocation::ThrustVector::Zero(layout.size());
}

void AllocationStage::solve(const allocation::Wrench& demand, double dt, Output& out) {
  // Slew from the last command, not the delivered thrust: the dead band would otherwise pin a
  // stopped thruster whenever one slew step is smaller than its start thrust.
  last_ = allocator_.allocate(demand, setup_.limits.slewed(last_.command_n, cfg_.slew_n_per_s, dt));
  out.thrust_n = last_.thrust_n;
  out.achieved = last_.tau_achieved;
}

const allocation::AllocationResult& AllocationStage::dry_run(const allocation::Wrench& demand) {
  allocator_.reset();
  last_ = allocator_.allocate(demand, setup_.limits);
  return last_;
}

void AllocationStage::neutral() {
  last_.thrust_n.setZero();
  last_.command_n.setZero();
  allocator_.reset();
}

}  // namespace scorpion::vehicle::control
