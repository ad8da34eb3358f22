// The fault catalogue and FaultSet: names round-trip, parameters are checked against their
// ranges with a message naming them, and re-injecting keeps the start time.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vehicle/sim/faults/FaultSet.hpp"

using namespace scorpion::vehicle::sim::faults;

TEST(FaultCatalogue, EveryFaultHasANameThatRoundTrips) {
  for (const auto& f : fault_catalogue()) {
    ASSERT_TRUE(fault_from_string(f.name).has_value()) << f.name;
    EXPECT_EQ(*fault_from_string(f.name), f.kind);
    EXPECT_FALSE(f.description.empty());
    EXPECT_NE(std::string(fault_names()).find(f.name), std::string::npos);
  }
  EXPECT_FALSE(fault_from_string("flood").has_value());
}

TEST(FaultSet, ParametersAreCheckedAndNamed) {
  FaultSet s;
  EXPECT_EQ(s.set(FaultKind::kThrusterReduced, {2, 0.5}, 10), "");
  EXPECT_TRUE(s.active(FaultKind::kThrusterReduced));
  const std::string why = s.set(FaultKind::kThrusterReduced, {2.5, 0.5}, 20);
  EXPECT_NE(why.find("thruster must be a whole number"), std::string::npos) << why;
  EXPECT_NE(s.set(FaultKind::kThrusterReduced, {2, 1.5}, 20).find("fraction"), std::string::npos);
  EXPECT_NE(s.set(FaultKind::kLeak, {std::nan(""), 0}, 20).find("pressure_rise_pa_per_s"),
            std::string::npos);
  // A refused change leaves the fault as it was; a new one keeps the start.
  EXPECT_DOUBLE_EQ(s.param(FaultKind::kThrusterReduced, 1), 0.5);
  EXPECT_EQ(s.set(FaultKind::kThrusterReduced, {2, 0.3}, 30), "");
  EXPECT_EQ(s.get(FaultKind::kThrusterReduced).since_mono_ns, 10);
  EXPECT_EQ(s.count(), 1);
  s.clear(FaultKind::kThrusterReduced);
  EXPECT_EQ(s.count(), 0);
}

TEST(FaultSet, DefaultsAreWithinTheirOwnRanges) {
  for (const auto& f : fault_catalogue()) {
    EXPECT_EQ(check_params(f.kind, default_params(f.kind)), "") << f.name;
  }
}
