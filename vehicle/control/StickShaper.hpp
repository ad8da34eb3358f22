#pragma once

namespace scorpion::vehicle::control {

// Dead zone, then expo, on one stick axis; the output keeps the input's sign and
// rises continuously from 0 at the dead-zone edge to 1 at full deflection.
class StickShaper {
 public:
  StickShaper(double dead_zone, double expo) : dead_zone_(dead_zone), expo_(expo) {}

  [[nodiscard]] double shape(double x) const;
  [[nodiscard]] bool outside_dead_zone(double x) const;
  [[nodiscard]] double dead_zone() const { return dead_zone_; }

 private:
  double dead_zone_;
  double expo_;  // 0 linear, 1 cubic
};

}  // namespace scorpion::vehicle::control
