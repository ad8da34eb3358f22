#include "server/tools/SensorsCommand.hpp"

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "server/tools/CliArgs.hpp"
#include "vehicle/core/ManualClock.hpp"
#include "vehicle/core/SteadyClock.hpp"
#include "vehicle/sensors/LinuxI2cDevice.hpp"
#include "vehicle/sensors/SensorProbe.hpp"
#include "vehicle/sim/devices/Bmp388Emulator.hpp"
#include "vehicle/sim/devices/Ms5837Emulator.hpp"

namespace scorpion::server::tools {
namespace {

namespace sensors = vehicle::sensors;
using nlohmann::json;

const char* kUsage =
    "Usage: scorpion sensors [--bus /dev/i2c-1] [--depth-address 0x76] [--hull-address 0x77]\n"
    "                        [--density KG_M3] [--simulated] [--json]\n"
    "  reads the depth sensor (MS5837: Bar02 or Bar30) and the hull's BMP388/390 once\n"
    "  --density   fluid density for depth: 997 fresh (default), 1029 salt\n"
    "  --simulated the same drivers against simulated chips (2 m of sea water, 12 C; hull 31 C)\n"
    "  exit 0 when every device was found, 3 when one is missing or wrong\n";

json result_json(const sensors::ProbeResult& r) {
  json j = {{"name", r.name},
            {"device", r.device},
            {"status", sensors::to_string(r.status)},
            {"detail", r.detail}};
  if (!r.advice.empty()) j["advice"] = r.advice;
  if (r.status == sensors::ProbeResult::Status::kFound) {
    j["pressure_pa"] = r.pressure_pa;
    j["temperature_c"] = r.temperature_c;
    if (std::isfinite(r.depth_m)) j["depth_m"] = r.depth_m;
  }
  return j;
}

bool address(CliArgs& a, const std::string& name, long& v) {
  if (!a.has(name)) return true;
  try {
    std::size_t used = 0;
    v = std::stol(a.value(name), &used, 0);
    if (used == a.value(name).size() && v >= 0x03 && v <= 0x77) return true;
  } catch (const std::exception&) {
  }
  return a.fail(name, "must be a 7-bit I2C address such as 0x76");
}

}  // namespace

int sensors_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs a("sensors", kUsage, err);
  if (!a.parse(args, {"--bus", "--depth-address", "--hull-address", "--density"},
               {"--simulated", "--json", "--help"}))
    return 2;
  if (a.has("--help")) {
    out << kUsage;
    return 0;
  }
  long depth_addr = 0x76, hull_addr = 0x77;
  double density = 997.0;
  if (!address(a, "--depth-address", depth_addr) || !address(a, "--hull-address", hull_addr) ||
      !a.number("--density", density))
    return 2;
  if (density < 900 || density > 1100) {
    a.fail("--density", "must be 900..1100 kg/m3 (997 fresh, 1029 salt)");
    return 2;
  }
  const std::string bus = a.has("--bus") ? a.value("--bus") : "/dev/i2c-1";

  std::vector<sensors::ProbeResult> results;
  if (a.has("--simulated")) {
    vehicle::core::ManualClock clock;
    vehicle::sim::devices::Ms5837Emulator depth(
        clock, vehicle::sim::devices::Ms5837Emulator::datasheet_prom(),
        sensors::Ms5837Model::k02BA);
    depth.set_environment(101300.0 + 1029.0 * 9.80665 * 2.0, 12.0);
    vehicle::sim::devices::Bmp388Emulator hull(
        clock, vehicle::sim::devices::Bmp388Emulator::reference_trimming());
    hull.set_environment(101325.0, 31.0);
    results.push_back(sensors::probe_depth_sensor(depth, clock, density));
    results.push_back(sensors::probe_hull_sensor(hull, clock));
  } else {
    const vehicle::core::SteadyClock clock;
    const auto probe = [&](long addr, bool is_depth) {
      sensors::LinuxI2cDevice dev(bus, static_cast<std::uint8_t>(addr));
      if (auto ec = dev.open())
        return sensors::bus_missing(is_depth ? "depth (MS5837)" : "hull (BMP388/390)",
                                    dev.describe(), ec);
      return is_depth ? sensors::probe_depth_sensor(dev, clock, density)
                      : sensors::probe_hull_sensor(dev, clock);
    };
    results.push_back(probe(depth_addr, true));
    results.push_back(probe(hull_addr, false));
  }

  bool all = true;
  json j = json::array();
  for (const auto& r : results) {
    all = all && r.status == sensors::ProbeResult::Status::kFound;
    if (a.has("--json")) {
      j.push_back(result_json(r));
      continue;
    }
    out << r.name << " on " << r.device << ": " << sensors::to_string(r.status) << ": " << r.detail
        << "\n";
    if (!r.advice.empty()) out << "  what to do: " << r.advice << "\n";
  }
  if (a.has("--json")) out << j.dump(2) << "\n";
  return all ? 0 : 3;
}

}  // namespace scorpion::server::tools
