#include "server/tools/ScorpionCli.hpp"

#include <charconv>
#include <iomanip>
#include <ostream>

#include "proto/ProtocolVersion.hpp"
#include "server/ServerConfig.hpp"
#include "vehicle/control/AllocationStage.hpp"

namespace scorpion::server::tools {

namespace {

const char* kUsage =
    "Usage: scorpion <command>\n"
    "  layout                 thrusters, effectiveness matrix B (tau = B f) and axis capacity\n"
    "  allocate X Y Z K M N   allocate a body wrench (N, N m): thrusts, PWM, current, achieved\n"
    "  config check FILE      validate a scorpiond configuration file\n"
    "  version                versions of this tool and of the wire protocol\n";

int layout(std::ostream& out) {
  const auto l = vehicle::allocation::vectored_6dof_layout();
  const vehicle::control::AllocationStage stage(l, {});
  const auto b = vehicle::allocation::effectiveness_matrix(l);
  out << std::fixed << std::setprecision(4);
  out << "thruster                      position (m)              axis\n";
  for (const auto& t : l.thrusters) {
    out << std::left << std::setw(28) << t.name << std::right;
    for (double p : t.position_m) out << std::setw(8) << p;
    out << "   ";
    for (double a : t.axis) out << std::setw(8) << a;
    out << "\n";
  }
  out << "\nB (rows X Y Z K M N, one column per thruster):\n";
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < b.cols(); ++c) out << std::setw(9) << b(r, c);
    out << "\n";
  }
  out << "\naxis capacity at 12 V (N, N, N, N m, N m, N m):";
  for (int k = 0; k < 6; ++k) out << " " << stage.axis_capacity()[k];
  out << "\n";
  return 0;
}

int allocate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.size() != 7) {
    err << "scorpion allocate: give six numbers X Y Z K M N (N and N m, body FRD)\n";
    return 2;
  }
  vehicle::allocation::Wrench w;
  for (int k = 0; k < 6; ++k) {
    const std::string& s = args[static_cast<std::size_t>(k + 1)];
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size()) {
      err << "scorpion allocate: '" << s << "' (component " << k + 1 << ") is not a number\n";
      return 2;
    }
    w[k] = v;
  }
  vehicle::control::AllocationStage stage(vehicle::allocation::vectored_6dof_layout(), {});
  const auto& r = stage.dry_run(w);
  out << std::fixed << std::setprecision(3);
  out << "thruster  thrust_n   pwm_us  current_a  saturated\n";
  for (int i = 0; i < r.thruster_count; ++i) {
    out << std::setw(8) << i + 1 << std::setw(10) << r.thrust_n[i] << std::setw(9) << r.pwm_us[i]
        << std::setw(11) << r.current_a[i] << std::setw(11)
        << (r.saturated[static_cast<std::size_t>(i)] ? "yes" : "no") << "\n";
  }
  out << "demand:  ";
  for (int k = 0; k < 6; ++k) out << " " << w[k];
  out << "\nachieved:";
  for (int k = 0; k < 6; ++k) out << " " << r.tau_achieved[k];
  out << "\ntotal current " << r.total_current_a << " A, angle " << r.angle_rad * 57.29578
      << " deg, status " << vehicle::allocation::to_string(r.status) << "\n";
  return 0;
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args[0] == "--help" || args[0] == "help") {
    (args.empty() ? err : out) << kUsage;
    return args.empty() ? 2 : 0;
  }
  try {
    if (args[0] == "version") {
      out << "scorpion 0.1.0, protocol " << proto::kProtocolVersion << "\n";
      return 0;
    }
    if (args[0] == "layout") return layout(out);
    if (args[0] == "allocate") return allocate(args, out, err);
    if (args[0] == "config" && args.size() == 3 && args[1] == "check") {
      ServerConfig cfg;
      load_config_file(args[2], cfg);
      out << args[2] << ": valid\n" << config_json(cfg).dump(2) << "\n";
      return 0;
    }
  } catch (const std::exception& e) {
    err << "scorpion: " << e.what() << "\n";
    return 1;
  }
  err << "scorpion: unknown command '" << args[0] << "'\n" << kUsage;
  return 2;
}

}  // namespace scorpion::server::tools
