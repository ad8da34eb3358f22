#include "vehicle/allocation/T200Table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "vehicle/allocation/T200EmbeddedData.hpp"

namespace scorpion::vehicle::allocation {

namespace {

constexpr double kNewtonPerKgf = 9.80665;  // standard gravity: Blue Robotics quote kgf
constexpr double kNeutralUs = 1500.0;

// Column indices in Blue Robotics' sheets: PWM, RPM, Current, Voltage, Power, Force (kgf), ...
constexpr int kColPwm = 0;
constexpr int kColCurrent = 2;
constexpr int kColVoltage = 3;
constexpr int kColKgf = 5;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

bool parse_number(std::string_view field, double& out) {
  field = trim(field);
  if (field.empty()) {
    return false;
  }
  const auto* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

struct ParsedSheet {
  double volts = 0;
  std::vector<T200Table::Row> rows;
};

// Parses one sheet; the first line may be a header (its first field is not a number).
ParsedSheet parse_sheet(std::string_view text, const std::string& source) {
  ParsedSheet sheet;
  double volts_sum = 0;
  int line_no = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    const std::string_view line = trim(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_no;
    if (line.empty()) {
      continue;
    }

    double fields[kColKgf + 1] = {};
    int count = 0;
    bool numeric = true;
    std::string_view rest = line;
    while (count <= kColKgf) {
      const auto comma = rest.find(',');
      if (!parse_number(rest.substr(0, comma), fields[count])) {
        numeric = false;
        break;
      }
      ++count;
      if (comma == std::string_view::npos) {
        break;
      }
      rest = rest.substr(comma + 1);
    }
    if (!numeric && line_no == 1 && sheet.rows.empty()) {
      continue;  // the header
    }
    if (!numeric || count <= kColKgf) {
      throw std::invalid_argument(source + ":" + std::to_string(line_no) +
                                  ": expected numbers in the columns PWM (us), RPM, Current (A), "
                                  "Voltage (V), Power (W), Force (kgf)");
    }
    sheet.rows.push_back({fields[kColPwm], fields[kColKgf] * kNewtonPerKgf, fields[kColCurrent]});
    volts_sum += fields[kColVoltage];
  }
  if (!sheet.rows.empty()) {
    sheet.volts = volts_sum / static_cast<double>(sheet.rows.size());
  }
  return sheet;
}

// Linear interpolation of one column over rows sorted by PWM; clamped at the ends.
template <typename Get>
double interpolate(const std::vector<T200Table::Row>& rows, double pwm_us, Get get) {
  if (rows.empty()) {
    return 0.0;
  }
  if (!(pwm_us > rows.front().pwm_us)) {
    return get(rows.front());
  }
  if (!(pwm_us < rows.back().pwm_us)) {
    return get(rows.back());
  }
  const auto hi = std::upper_bound(rows.begin(), rows.end(), pwm_us,
                                   [](double p, const T200Table::Row& r) { return p < r.pwm_us; });
  const auto lo = hi - 1;
  const double u = (pwm_us - lo->pwm_us) / (hi->pwm_us - lo->pwm_us);
  return get(*lo) + u * (get(*hi) - get(*lo));
}

}  // namespace

T200Table T200Table::from_rows(double volts, std::vector<Row> rows, const std::string& source) {
  if (rows.size() < 3) {
    throw std::invalid_argument(source + ": a T200 table needs at least three rows, it has " +
                                std::to_string(rows.size()));
  }
  bool has_neutral = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && !(rows[i].pwm_us > rows[i - 1].pwm_us)) {
      throw std::invalid_argument(source + ": PWM must increase from row to row (row " +
                                  std::to_string(i + 1) + " does not)");
    }
    has_neutral = has_neutral || rows[i].pwm_us == kNeutralUs;
  }
  if (!has_neutral) {
    throw std::invalid_argument(source + ": the table needs a row at the 1500 us neutral");
  }

  T200Table t;
  t.voltage_ = volts;
  t.rows_ = std::move(rows);
  t.fit_ = t.rows_;
  // Walk outward from neutral keeping the strongest thrust so far: the fit is monotone, and
  // inverting it picks the PWM nearest neutral that reaches a thrust.
  const auto neutral =
      static_cast<std::size_t>(std::find_if(t.rows_.begin(), t.rows_.end(),
                                            [](const Row& r) { return r.pwm_us == kNeutralUs; }) -
                               t.rows_.begin());
  double strongest = 0.0;
  for (std::size_t i = neutral; i < t.fit_.size(); ++i) {
    strongest = std::max(strongest, t.rows_[i].thrust_n);
    t.fit_[i].thrust_n = strongest;
  }
  strongest = 0.0;
  for (std::size_t i = neutral + 1; i-- > 0;) {
    strongest = std::min(strongest, t.rows_[i].thrust_n);
    t.fit_[i].thrust_n = strongest;
  }
  return t;
}

T200Table T200Table::from_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("T200Table::from_csv: cannot open '" + path +
                             "'; check the path and its permissions");
  }
  std::ostringstream text;
  text << in.rdbuf();
  ParsedSheet sheet = parse_sheet(text.str(), path);
  return from_rows(sheet.volts, std::move(sheet.rows), path);
}

T200Table T200Table::at_voltage(double volts) {
  const auto tables = detail::embedded_t200_tables();
  if (tables.empty() || !(volts >= tables.front().volts && volts <= tables.back().volts)) {
    throw std::invalid_argument("T200Table::at_voltage: " + std::to_string(volts) +
                                " V is outside the measured 10-20 V range of the T200 tables; "
                                "set the thruster supply voltage within it");
  }
  auto load = [](const detail::EmbeddedT200Csv& e) {
    const std::string source = "embedded " + std::string(e.name);
    ParsedSheet sheet = parse_sheet(e.text, source);
    return from_rows(e.volts, std::move(sheet.rows), source);
  };
  std::size_t upper = 1;
  while (upper + 1 < tables.size() && volts > tables[upper].volts) {
    ++upper;
  }
  const auto& a = tables[upper - 1];
  const auto& b = tables[upper];
  if (volts == a.volts) {
    return load(a);
  }
  if (volts == b.volts) {
    return load(b);
  }

  const T200Table low = load(a);
  const T200Table high = load(b);
  const double w = (volts - a.volts) / (b.volts - a.volts);
  std::vector<Row> rows = low.rows_;
  for (Row& r : rows) {
    r.thrust_n += w * (high.thrust_at_pwm(r.pwm_us) - r.thrust_n);
    r.current_a += w * (high.current_at_pwm(r.pwm_us) - r.current_a);
  }
  return from_rows(volts, std::move(rows),
                   "T200 tables interpolated at " + std::to_string(volts) + " V");
}

double T200Table::thrust_at_pwm(double pwm_us) const {
  return interpolate(rows_, pwm_us, [](const Row& r) { return r.thrust_n; });
}

double T200Table::current_at_pwm(double pwm_us) const {
  return interpolate(rows_, pwm_us, [](const Row& r) { return r.current_a; });
}

double T200Table::max_forward_n() const {
  return fit_.empty() ? 0.0 : fit_.back().thrust_n;
}

double T200Table::max_reverse_n() const {
  return fit_.empty() ? 0.0 : -fit_.front().thrust_n;
}

double T200Table::pwm_for_thrust(double thrust_n) const {
  if (fit_.empty() || thrust_n == 0.0 || std::isnan(thrust_n)) {
    return kNeutralUs;
  }
  const auto by_thrust = [](const Row& r, double t) { return r.thrust_n < t; };
  if (thrust_n > 0.0) {
    if (thrust_n >= fit_.back().thrust_n) {
      // Saturated: the first PWM that reaches the strongest thrust.
      return std::lower_bound(fit_.begin(), fit_.end(), fit_.back().thrust_n, by_thrust)->pwm_us;
    }
    const auto hi = std::lower_bound(fit_.begin(), fit_.end(), thrust_n, by_thrust);
    const auto lo =
        hi - 1;  // lo->thrust_n < thrust_n <= hi->thrust_n, and lo is at or past neutral
    return lo->pwm_us +
           (thrust_n - lo->thrust_n) / (hi->thrust_n - lo->thrust_n) * (hi->pwm_us - lo->pwm_us);
  }
  const auto above = [](double t, const Row& r) { return t < r.thrust_n; };
  if (thrust_n <= fit_.front().thrust_n) {
    return (std::upper_bound(fit_.begin(), fit_.end(), fit_.front().thrust_n, above) - 1)->pwm_us;
  }
  const auto hi = std::upper_bound(fit_.begin(), fit_.end(), thrust_n, above);
  const auto lo =
      hi - 1;  // lo->thrust_n <= thrust_n < hi->thrust_n, and hi is at or before neutral
  return lo->pwm_us +
         (thrust_n - lo->thrust_n) / (hi->thrust_n - lo->thrust_n) * (hi->pwm_us - lo->pwm_us);
}

double T200Table::current_for_thrust(double thrust_n) const {
  return current_at_pwm(pwm_for_thrust(thrust_n));
}

}  // namespace scorpion::vehicle::allocation
