#include "vehicle/sensors/SensorProbe.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "vehicle/sensors/Bmp388.hpp"
#include "vehicle/sensors/Ms5837.hpp"
#include "vehicle/sensors/SensorError.hpp"

namespace scorpion::vehicle::sensors {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ProbeResult failed(ProbeResult r, std::error_code ec) {
  r.pressure_pa = r.temperature_c = r.depth_m = kNaN;
  r.detail = ec.message();
  const bool wrong = ec.category() == sensor_category();
  r.status = wrong ? ProbeResult::Status::kWrong : ProbeResult::Status::kMissing;
  r.advice = wrong ? "check the part and its address in the configuration"
                   : "check the cable, the sensor's power and the configured bus and address "
                     "(i2cdetect -y N lists what answers)";
  return r;
}

}  // namespace

const char* to_string(ProbeResult::Status s) {
  switch (s) {
    case ProbeResult::Status::kFound:
      return "found";
    case ProbeResult::Status::kMissing:
      return "missing";
    case ProbeResult::Status::kWrong:
      return "wrong";
  }
  return "missing";
}

ProbeResult probe_depth_sensor(I2cDevice& device, const core::Clock& clock,
                               double fluid_density_kg_m3) {
  ProbeResult r;
  r.name = "depth (MS5837)";
  r.device = device.describe();
  Ms5837 s(device, clock);
  if (auto ec = s.init()) return failed(std::move(r), ec);
  r.name =
      s.model() == Ms5837Model::k02BA ? "depth (Bar02, MS5837-02BA)" : "depth (Bar30, MS5837-30BA)";
  Ms5837Reading m;
  if (auto ec = s.read(m)) return failed(std::move(r), ec);
  r.status = ProbeResult::Status::kFound;
  r.pressure_pa = m.pressure_pa;
  r.temperature_c = m.temperature_c;
  r.depth_m = depth_from_pressure(m.pressure_pa, fluid_density_kg_m3);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.0f Pa, %.2f C, depth %.3f m at %.0f kg/m3", r.pressure_pa,
                r.temperature_c, r.depth_m, fluid_density_kg_m3);
  r.detail = buf;
  return r;
}

ProbeResult probe_hull_sensor(I2cDevice& device, const core::Clock& clock) {
  ProbeResult r;
  r.name = "hull (BMP388/390)";
  r.device = device.describe();
  Bmp388 s(device, clock);
  if (auto ec = s.init()) return failed(std::move(r), ec);
  r.name = s.chip_id() == Bmp388::kChipIdBmp390 ? "hull (BMP390)" : "hull (BMP388)";
  Bmp388Reading m;
  if (auto ec = s.read(m)) return failed(std::move(r), ec);
  r.status = ProbeResult::Status::kFound;
  r.pressure_pa = m.pressure_pa;
  r.temperature_c = m.temperature_c;
  r.depth_m = kNaN;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.1f Pa, %.2f C", r.pressure_pa, r.temperature_c);
  r.detail = buf;
  return r;
}

ProbeResult bus_missing(std::string name, std::string device, std::error_code ec) {
  ProbeResult r;
  r.name = std::move(name);
  r.device = std::move(device);
  r = failed(std::move(r), ec);
  r.status = ProbeResult::Status::kMissing;
  r.advice =
      "enable I2C (raspi-config, or dtparam=i2c_arm=on in /boot/firmware/config.txt) and "
      "check that the configured bus exists (ls /dev/i2c-*)";
  return r;
}

}  // namespace scorpion::vehicle::sensors
