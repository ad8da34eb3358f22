#include "server/tools/ScorpionCli.hpp"

#include <charconv>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "proto/ProtocolVersion.hpp"
#include "server/ServerConfig.hpp"
#include "server/tools/CalibrateCommand.hpp"
#include "server/tools/DetectCommand.hpp"
#include "server/tools/EvalCommand.hpp"
#include "server/tools/MavlinkCommand.hpp"
#include "server/tools/MeasureCommand.hpp"
#include "server/tools/SensorsCommand.hpp"
#include "server/tools/StitchCommand.hpp"
#include "server/tools/SynthCommand.hpp"
#include "server/tools/UserCommand.hpp"
#include "vehicle/control/AllocationStage.hpp"
#include "vehicle/scenario/ScenarioRunner.hpp"
#include "vehicle/scenario/SvgPlot.hpp"
#include "vehicle/scenario/TraceWriter.hpp"

namespace scorpion::server::tools {

namespace {

const char* kUsage =
    "Usage: scorpion <command>\n"
    "  layout [--config FILE] thrusters, effectiveness matrix B (tau = B f) and axis capacity\n"
    "  allocate X Y Z K M N [--config FILE]\n"
    "                         allocate a body wrench (N, N m): thrusts, PWM, current, achieved\n"
    "                         (--config: the thrusters and bus voltage of a scorpiond config)\n"
    "  config check FILE      validate a scorpiond configuration file\n"
    "  sim --scenario FILE --report OUT.json [--trace OUT.csv] [--plot OUT.svg]\n"
    "                         run a scripted dive (docs/scenarios.md) at full speed through\n"
    "                         the real control loop and simulator; report, trace, plot\n"
    "  detect --image FILE|--dir DIR [--detector NAME] [--model M.onnx --layout L --classes F]\n"
    "         [--json]        run the vehicle's detectors on still images (scorpion detect "
    "--help)\n"
    "  synth --kind markers|cracks|objects --count N --seed S --out DIR\n"
    "                         a labelled set (PNG, YOLO labels, truth sidecars) from the renderer\n"
    "  synth --kind chessboard --count N --seed S --out DIR [--camera front|wide]\n"
    "                         calibration views of a 9x6 board (25 mm) and the true lens\n"
    "  calibrate --dir DIR --board 9x6 --square 0.025 [--out FILE.yml] [--json]\n"
    "                         solve a camera from chessboard views (OpenCV YAML out)\n"
    "  measure --image F --calib C.yml --ref x1,y1,x2,y2,LENGTH --points x1,y1,x2,y2[,...]\n"
    "          [--json]       lengths on a still from a reference of known length\n"
    "  stitch --dir DIR --out PANO.jpg [--calib C.yml] [--width N] [--json]\n"
    "                         a 360-degree equirectangular photosphere from overlapping photos\n"
    "  eval --dataset DIR --detector NAME[,NAME...] [--score S] [--option K=V]... [--json]\n"
    "                         precision, recall, F1, AP@0.5, mAP@0.5:0.95, confusion matrix\n"
    "  mavlink decode|encode|messages [--in FILE] [--hex]\n"
    "                         MAVLink frames to JSON lines and back (scorpion mavlink --help)\n"
    "  user add NAME --role R --password-stdin | list | remove NAME [--config FILE]\n"
    "                         the vehicle's accounts (auth.accounts_file)\n"
    "  sensors [--bus /dev/i2c-1] [--simulated] [--json]\n"
    "                         read the Pi's depth (Bar02/Bar30) and hull (BMP388/390) sensors\n"
    "  version                versions of this tool and of the wire protocol\n";

// `--config FILE` among the arguments: removed from them and loaded (the built-in layout and
// a 12 V bus without it).
ServerConfig vehicle_config(std::vector<std::string>& args) {
  ServerConfig cfg;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] != "--config") continue;
    if (i + 1 >= args.size()) throw std::runtime_error("--config needs a file name");
    load_config_file(args[i + 1], cfg);
    args.erase(args.begin() + static_cast<std::ptrdiff_t>(i),
               args.begin() + static_cast<std::ptrdiff_t>(i + 2));
    break;
  }
  return cfg;
}

int layout(const ServerConfig& cfg, std::ostream& out) {
  const auto& l = cfg.thrusters;
  const vehicle::control::AllocationStage stage(l, cfg.allocation);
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
  out << "\naxis capacity at " << cfg.allocation.bus_voltage_v << " V (N, N, N, N m, N m, N m):";
  for (int k = 0; k < 6; ++k) out << " " << stage.axis_capacity()[k];
  out << "\n";
  return 0;
}

int allocate(const ServerConfig& cfg, const std::vector<std::string>& args, std::ostream& out,
             std::ostream& err) {
  if (args.size() != 7) {
    err << "scorpion allocate: give six numbers X Y Z K M N (N and N m, body FRD)\n";
    return 2;
  }
  vehicle::allocation::Wrench w;
  for (int k = 0; k < 6; ++k) {
    const std::string& s = args[static_cast<std::size_t>(k) + 1];
    double v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size()) {
      err << "scorpion allocate: '" << s << "' (component " << k + 1 << ") is not a number\n";
      return 2;
    }
    w[k] = v;
  }
  vehicle::control::AllocationStage stage(cfg.thrusters, cfg.allocation);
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

// Writes text to a file; false (with a message naming the file) when it cannot.
bool write_file(const std::string& path, const std::string& text, std::ostream& err) {
  std::ofstream f(path);
  if (f) f << text;
  if (!f) {
    err << "scorpion sim: cannot write '" << path << "': check the folder exists and is writable\n";
    return false;
  }
  return true;
}

int sim(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string scenario, report, trace, plot;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string* target = args[i] == "--scenario" ? &scenario
                          : args[i] == "--report" ? &report
                          : args[i] == "--trace"  ? &trace
                          : args[i] == "--plot"   ? &plot
                                                  : nullptr;
    if (target == nullptr || i + 1 >= args.size()) {
      err << "scorpion sim: '" << args[i] << "' "
          << (target == nullptr ? "is not an option" : "needs a file name") << "\n"
          << "usage: scorpion sim --scenario FILE --report OUT.json [--trace OUT.csv] "
             "[--plot OUT.svg]\n";
      return 2;
    }
    *target = args[++i];
  }
  if (scenario.empty() || report.empty()) {
    err << "scorpion sim: --scenario and --report are required\n"
        << "usage: scorpion sim --scenario FILE --report OUT.json [--trace OUT.csv] "
           "[--plot OUT.svg]\n";
    return 2;
  }
  const vehicle::scenario::Scenario sc = vehicle::scenario::load_scenario_file(scenario);
  std::vector<vehicle::scenario::TraceRow> rows;
  const bool want_rows = !trace.empty() || !plot.empty();
  const auto r = vehicle::scenario::ScenarioRunner(sc).run(want_rows ? &rows : nullptr);
  if (!write_file(report, r.to_json().dump(2) + "\n", err)) return 1;
  if (!trace.empty()) {
    std::ostringstream csv;
    vehicle::scenario::TraceWriter::write(csv, rows);
    if (!write_file(trace, csv.str(), err)) return 1;
  }
  if (!plot.empty() && !write_file(plot, vehicle::scenario::SvgPlot::render(rows, r), err)) {
    return 1;
  }
  out << std::setprecision(4) << sc.name << " (" << sc.duration_s << " s, window "
      << sc.window_start_s << "-" << sc.window_end_s << " s, sensors " << sc.sensor_profile << ")\n"
      << "  horizontal error: estimate max " << r.control_horizontal_m.max() << " m rms "
      << r.control_horizontal_m.rms() << " m; truth max " << r.truth_horizontal_m.max() << " m rms "
      << r.truth_horizontal_m.rms() << " m\n"
      << "  depth max " << r.depth_m.max() << " m, yaw max " << r.yaw_deg.max()
      << " deg, saturated " << r.time_saturated_s << " s, energy " << r.energy_j << " J\n"
      << "  final mode " << r.final_mode << (r.final_armed ? ", armed" : ", disarmed") << ", "
      << r.refused.size() << " refused command(s), " << r.alerts.size() << " alert(s)\n"
      << "  report: " << report << "\n";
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
    if (args[0] == "layout" || args[0] == "allocate") {
      auto rest = args;
      const ServerConfig cfg = vehicle_config(rest);
      return rest[0] == "layout" ? layout(cfg, out) : allocate(cfg, rest, out, err);
    }
    if (args[0] == "sim") return sim(args, out, err);
    if (args[0] == "detect") return DetectCommand::run(args, out, err);
    if (args[0] == "synth") return synth_command(args, out, err);
    if (args[0] == "calibrate") return calibrate_command(args, out, err);
    if (args[0] == "measure") return measure_command(args, out, err);
    if (args[0] == "stitch") return stitch_command(args, out, err);
    if (args[0] == "eval") return eval_command(args, out, err);
    if (args[0] == "mavlink") return mavlink_command(args, std::cin, out, err);
    if (args[0] == "user") return user_command(args, std::cin, out, err);
    if (args[0] == "sensors") return sensors_command(args, out, err);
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
