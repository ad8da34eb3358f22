#include "vehicle/sensors/SensorError.hpp"

#include <string>

namespace scorpion::vehicle::sensors {
namespace {

class Category final : public std::error_category {
 public:
  [[nodiscard]] const char* name() const noexcept override { return "sensor"; }
  [[nodiscard]] std::string message(int ev) const override {
    switch (static_cast<SensorError>(ev)) {
      case SensorError::kCrcMismatch:
        return "calibration CRC mismatch (check the wiring and pull-ups, or replace the sensor)";
      case SensorError::kUnknownModel:
        return "calibration names no sensor model we know (check the part number)";
      case SensorError::kWrongChipId:
        return "another chip answers at this address (check the configured bus and address)";
      case SensorError::kNotReady:
        return "conversion not finished in the datasheet's time (check the supply and the bus)";
      case SensorError::kNotInitialised:
        return "sensor read before it was initialised";
    }
    return "unknown sensor error";
  }
};

}  // namespace

const std::error_category& sensor_category() {
  static const Category c;
  return c;
}

}  // namespace scorpion::vehicle::sensors
