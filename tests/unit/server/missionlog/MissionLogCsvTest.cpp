// The mission log's rows: a field for every column, units as documented, empty where a value is
// not known or not held, text quoted only where CSV needs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "server/missionlog/EventCsv.hpp"
#include "server/missionlog/TelemetryCsv.hpp"

using scorpion::server::missionlog::EventCsv;
using scorpion::server::missionlog::TelemetryCsv;
using scorpion::vehicle::control::ControlMode;
using scorpion::vehicle::control::ControlSnapshot;

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line.substr(0, line.find('\n')));
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line[line.find('\n') - 1] == ',') out.emplace_back();
  return out;
}

std::string column(const std::string& header, const std::string& row, const std::string& name) {
  const auto h = fields(header);
  const auto r = fields(row);
  const auto it = std::find(h.begin(), h.end(), name);
  EXPECT_NE(it, h.end()) << name;
  return it == h.end() ? "" : r.at(static_cast<std::size_t>(it - h.begin()));
}

ControlSnapshot diving() {
  ControlSnapshot s;
  s.state.t_utc_us = 1'797'931'852'337'062;
  s.state.t_mono_ns = 37'031'936'081'664;
  s.armed = true;
  s.mode = ControlMode::kDepthHold;
  s.state.depth_m = 4.25;
  // Heading 270 degrees (yaw -90): a quaternion about z.
  const double half = -M_PI / 4;
  s.state.attitude_wxyz = {std::cos(half), 0, 0, std::sin(half)};
  s.state.position_valid = false;
  s.state.velocity_body = {0.3, -0.1, 0.0};
  s.state.rates_body = {0, 0, M_PI / 18};  // 10 deg/s
  s.state.internal_humidity_pct = -1;      // no sensor
  s.state.bus_voltage_v = 15.9;
  s.depth_held = true;
  s.depth_setpoint_m = 4.2;
  s.thruster_count = 2;
  s.state.thrust_n = {12.5, -3.0};
  s.pwm_us = {1700, 1420};
  return s;
}

}  // namespace

TEST(TelemetryCsv, EveryColumnHasItsFieldInTheDocumentedUnits) {
  const std::string h = TelemetryCsv::header(3);
  std::string row;
  TelemetryCsv::append_row(row, diving(), 3);
  EXPECT_EQ(row.back(), '\n');
  EXPECT_EQ(fields(h).size(), fields(row).size());
  EXPECT_EQ(column(h, row, "t_utc_us"), "1797931852337062");
  EXPECT_EQ(column(h, row, "armed"), "1");
  EXPECT_EQ(column(h, row, "mode"), "depth_hold");
  EXPECT_EQ(column(h, row, "depth_m"), "4.250");
  EXPECT_EQ(column(h, row, "heading_deg"), "270.00");
  EXPECT_EQ(column(h, row, "r_dps"), "10.00");
  EXPECT_EQ(column(h, row, "u_mps"), "0.300");
  EXPECT_EQ(column(h, row, "t1_thrust_n"), "12.50");
  EXPECT_EQ(column(h, row, "t2_pwm_us"), "1420");
}

TEST(TelemetryCsv, UnknownAndNotHeldAreEmpty) {
  const std::string h = TelemetryCsv::header(3);
  std::string row;
  TelemetryCsv::append_row(row, diving(), 3);
  EXPECT_EQ(column(h, row, "north_m"), "") << "no position";
  EXPECT_EQ(column(h, row, "hull_humidity_pct"), "") << "no humidity sensor";
  EXPECT_EQ(column(h, row, "depth_setpoint_m"), "4.200");
  EXPECT_EQ(column(h, row, "heading_setpoint_deg"), "") << "heading is the pilot's";
  EXPECT_EQ(column(h, row, "t3_thrust_n"), "") << "the snapshot has two thrusters";
}

TEST(EventCsv, TextIsQuotedOnlyWhereCsvNeedsIt) {
  EventCsv::Event e;
  e.t_utc_us = 1;
  e.t_mono_ns = 2;
  e.kind = "alert";
  e.code = "leak";
  e.severity = "critical";
  e.detail = "active";
  e.message = "water in the hull, \"front\" probe: surface now";
  std::string row;
  EventCsv::append_row(row, e);
  EXPECT_EQ(
      row,
      "1,2,alert,leak,critical,active,,\"water in the hull, \"\"front\"\" probe: surface now\"\n");
  EXPECT_EQ(EventCsv::header(), "t_utc_us,t_mono_ns,kind,code,severity,detail,who,message\n");
}
