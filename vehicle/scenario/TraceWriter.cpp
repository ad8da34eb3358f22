#include "vehicle/scenario/TraceWriter.hpp"

#include <ostream>
#include <string_view>

#include "vehicle/control/ControlMode.hpp"

namespace scorpion::vehicle::scenario {

void TraceWriter::write(std::ostream& out, const std::vector<TraceRow>& rows) {
  out << "t_s,mode,truth_north_m,truth_east_m,truth_depth_m,est_north_m,est_east_m,est_depth_m,"
         "setpoint_north_m,setpoint_east_m,setpoint_depth_m,position_held,truth_yaw_deg,"
         "yaw_setpoint_deg,control_error_m,truth_error_m,nav_sigma_m,current_north_m_s,"
         "current_east_m_s,bus_power_w,force_x_n,force_y_n,force_z_n,torque_x_n_m,torque_y_n_m,"
         "torque_z_n_m,saturated\n";
  for (const auto& r : rows) {
    out << r.t_s << ',' << control::to_string(static_cast<control::ControlMode>(r.mode));
    for (double v : r.truth_ned_m) out << ',' << v;
    for (double v : r.estimate_ned_m) out << ',' << v;
    for (double v : r.setpoint_ned_m) out << ',' << v;
    out << ',' << (r.position_held ? 1 : 0) << ',' << r.truth_yaw_deg << ',' << r.yaw_setpoint_deg
        << ',' << r.control_error_m << ',' << r.truth_error_m << ',' << r.nav_sigma_m << ','
        << r.current_ne_m_s[0] << ',' << r.current_ne_m_s[1] << ',' << r.bus_power_w;
    for (double v : r.wrench_demand) out << ',' << v;
    out << ',' << (r.saturated ? 1 : 0) << '\n';
  }
}

}  // namespace scorpion::vehicle::scenario
