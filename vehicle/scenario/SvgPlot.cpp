#include "vehicle/scenario/SvgPlot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace scorpion::vehicle::scenario {

namespace {

struct Box {
  double x, y, w, h;      // pixels
  double x0, x1, y0, y1;  // data range
  [[nodiscard]] double px(double v) const { return x + (v - x0) / (x1 - x0) * w; }
  [[nodiscard]] double py(double v) const { return y + h - (v - y0) / (y1 - y0) * h; }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

void polyline(std::ostringstream& o, const Box& b, const std::vector<TraceRow>& rows,
              const std::function<bool(const TraceRow&, double&, double&)>& xy, const char* colour,
              const char* dash = nullptr) {
  o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.2\"";
  if (dash != nullptr) o << " stroke-dasharray=\"" << dash << "\"";
  o << " points=\"";
  for (const auto& r : rows) {
    double x = 0, y = 0;
    if (!xy(r, x, y)) continue;
    o << num(b.px(x)) << ',' << num(b.py(std::clamp(y, b.y0, b.y1))) << ' ';
  }
  o << "\"/>\n";
}

void frame(std::ostringstream& o, const Box& b, const std::string& title, const std::string& xl,
           const std::string& yl) {
  o << "<rect x=\"" << num(b.x) << "\" y=\"" << num(b.y) << "\" width=\"" << num(b.w)
    << "\" height=\"" << num(b.h) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  o << "<text x=\"" << num(b.x) << "\" y=\"" << num(b.y - 8) << "\" font-size=\"13\">" << title
    << "</text>\n";
  o << "<text x=\"" << num(b.x + b.w / 2) << "\" y=\"" << num(b.y + b.h + 30)
    << "\" font-size=\"11\" text-anchor=\"middle\">" << xl << "</text>\n";
  o << "<text x=\"" << num(b.x - 42) << "\" y=\"" << num(b.y + b.h / 2)
    << "\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 " << num(b.x - 42) << ' '
    << num(b.y + b.h / 2) << ")\">" << yl << "</text>\n";
  for (int i = 0; i <= 4; ++i) {
    const double fx = b.x0 + (b.x1 - b.x0) * i / 4.0;
    const double fy = b.y0 + (b.y1 - b.y0) * i / 4.0;
    o << "<text x=\"" << num(b.px(fx)) << "\" y=\"" << num(b.y + b.h + 14)
      << "\" font-size=\"10\" text-anchor=\"middle\">" << label(fx) << "</text>\n";
    o << "<text x=\"" << num(b.x - 4) << "\" y=\"" << num(b.py(fy) + 3)
      << "\" font-size=\"10\" text-anchor=\"end\">" << label(fy) << "</text>\n";
  }
}

}  // namespace

std::string SvgPlot::render(const std::vector<TraceRow>& rows, const ScenarioReport& report) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1100\" height=\"520\" "
       "font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"20\" y=\"24\" font-size=\"15\">" << report.name << " (seed " << report.seed
    << ", sensors " << report.sensor_profile << "): truth error max "
    << label(report.truth_horizontal_m.max()) << " m, control error max "
    << label(report.control_horizontal_m.max()) << " m</text>\n";

  // Trajectory: east to the right, north up, equal scales, around the setpoint.
  double lo_n = 1e9, hi_n = -1e9, lo_e = 1e9, hi_e = -1e9;
  for (const auto& r : rows) {
    for (const auto& p : {r.truth_ned_m, r.estimate_ned_m}) {
      lo_n = std::min(lo_n, p[0]);
      hi_n = std::max(hi_n, p[0]);
      lo_e = std::min(lo_e, p[1]);
      hi_e = std::max(hi_e, p[1]);
    }
  }
  if (rows.empty()) lo_n = hi_n = lo_e = hi_e = 0;
  const double span = std::max({hi_n - lo_n, hi_e - lo_e, 0.1}) * 1.1;
  const double cn = 0.5 * (lo_n + hi_n), ce = 0.5 * (lo_e + hi_e);
  const Box traj{70, 60, 400, 400, ce - span / 2, ce + span / 2, cn - span / 2, cn + span / 2};
  frame(o, traj, "trajectory (north up)", "east (m)", "north (m)");
  polyline(
      o, traj, rows,
      [](const TraceRow& r, double& x, double& y) {
        x = r.truth_ned_m[1];
        y = r.truth_ned_m[0];
        return true;
      },
      "#1f77b4");
  polyline(
      o, traj, rows,
      [](const TraceRow& r, double& x, double& y) {
        x = r.estimate_ned_m[1];
        y = r.estimate_ned_m[0];
        return true;
      },
      "#ff7f0e", "4 2");
  polyline(
      o, traj, rows,
      [](const TraceRow& r, double& x, double& y) {
        x = r.setpoint_ned_m[1];
        y = r.setpoint_ned_m[0];
        return r.position_held;
      },
      "#2ca02c");

  // Errors over time.
  const double t1 = rows.empty() ? 1.0 : std::max(rows.back().t_s, 1e-3);
  double emax = 0.05;
  for (const auto& r : rows) {
    if (r.t_s >= report.window_start_s) emax = std::max({emax, r.truth_error_m, r.control_error_m});
  }
  const Box err{570, 60, 500, 400, 0, t1, -emax * 0.5, emax * 1.1};
  o << "<rect x=\"" << num(err.px(report.window_start_s)) << "\" y=\"" << num(err.y)
    << "\" width=\"" << num(err.px(report.window_end_s) - err.px(report.window_start_s))
    << "\" height=\"" << num(err.h) << "\" fill=\"#f2f2f2\"/>\n";
  frame(o, err, "errors (evaluation window shaded)", "time (s)", "m (yaw: deg / 100)");
  polyline(
      o, err, rows,
      [](const TraceRow& r, double& x, double& y) {
        x = r.t_s;
        y = r.truth_error_m;
        return r.position_held;
      },
      "#1f77b4");
  polyline(
      o, err, rows,
      [](const TraceRow& r, double& x, double& y) {
        x = r.t_s;
        y = r.control_error_m;
        return r.position_held;
      },
      "#ff7f0e");
  polyline(
      o, err, rows,
      [](const TraceRow& r, double& x, double& y) {
        x = r.t_s;
        y = r.truth_ned_m[2] - r.setpoint_ned_m[2];
        return true;
      },
      "#9467bd");
  polyline(
      o, err, rows,
      [](const TraceRow& r, double& x, double& y) {
        x = r.t_s;
        y = std::remainder(r.truth_yaw_deg - r.yaw_setpoint_deg, 360.0) / 100;
        return true;
      },
      "#8c564b");
  const char* legend[][2] = {{"#1f77b4", "truth (trajectory), truth - setpoint (errors)"},
                             {"#ff7f0e", "estimate, estimate - setpoint"},
                             {"#2ca02c", "held setpoint"},
                             {"#9467bd", "depth error"},
                             {"#8c564b", "yaw error / 100"}};
  for (int i = 0; i < 5; ++i) {
    o << "<line x1=\"" << 70 + i * 200 << "\" y1=\"505\" x2=\"" << 90 + i * 200
      << "\" y2=\"505\" stroke=\"" << legend[i][0] << "\" stroke-width=\"2\"/>"
      << "<text x=\"" << 95 + i * 200 << "\" y=\"509\" font-size=\"10\">" << legend[i][1]
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace scorpion::vehicle::scenario
