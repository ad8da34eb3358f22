#include "server/manipulator/ManipulatorService.hpp"

#include <cmath>

#include "vehicle/manipulator/ManipulatorLayouts.hpp"

namespace scorpion::server::manipulator {
namespace {

using nlohmann::json;
namespace man = vehicle::manipulator;

constexpr double kPeriodS = 0.01;
constexpr std::int64_t kDeadManNs =
    300'000'000;  // an operator's input older than this stops the arm

const char* kind_name(man::AxisKind k) {
  switch (k) {
    case man::AxisKind::kJoint:
      return "joint";
    case man::AxisKind::kContinuous:
      return "continuous";
    case man::AxisKind::kGripper:
      return "gripper";
  }
  return "joint";
}

}  // namespace

ManipulatorService::ManipulatorService(const vehicle::core::Clock& clock, bool simulated)
    : clock_(clock) {
  if (!simulated) return;
  for (auto [name, axes] :
       {std::pair{"stinger", man::stinger_axes()}, std::pair{"pincer", man::pincer_axes()}}) {
    auto sim = std::make_unique<vehicle::sim::arm::SimArm>(axes);
    arms_.push_back({man::Manipulator(name, axes, kDeadManNs), std::move(sim)});
  }
  // Something to grip in the default dive: a 30 mm pipe between Stinger's jaws.
  arms_.front().sim->set_object(0.03);
}

ManipulatorService::~ManipulatorService() {
  stop();
}

void ManipulatorService::start() {
  if (arms_.empty() || running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void ManipulatorService::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void ManipulatorService::run() {
  auto next = clock_.now_mono_ns();
  const auto period = static_cast<std::int64_t>(kPeriodS * 1e9);
  while (running_) {
    step(kPeriodS);
    next += period;
    // After a stall (a suspended process), resume from now rather than catch up in a burst.
    if (clock_.now_mono_ns() > next + 10 * period) next = clock_.now_mono_ns();
    clock_.sleep_until_mono_ns(next);
  }
}

void ManipulatorService::step(double dt_s) {
  const std::lock_guard lock(mu_);
  const auto now = clock_.now_mono_ns();
  for (auto& a : arms_) {
    const auto duties = a.ctl.step(now, dt_s, a.sim->feedback());
    a.sim->step(duties, dt_s);
  }
}

std::optional<proto::FieldError> ManipulatorService::command(const std::string& arm,
                                                             const json& axes,
                                                             const std::string& field_prefix) {
  const std::lock_guard lock(mu_);
  Arm* target = nullptr;
  std::string names;
  for (auto& a : arms_) {
    names += (names.empty() ? "" : ", ") + a.ctl.name();
    if (a.ctl.name() == arm) target = &a;
  }
  if (target == nullptr) {
    return proto::FieldError{"unknown_arm",
                             "no manipulator '" + arm + "' on this vehicle; there are: " +
                                 (names.empty() ? std::string("none") : names),
                             "arm"};
  }
  const std::size_t n = target->ctl.axis_count();
  std::vector<double> cmds(n, 0.0);
  const auto value = [&](const json& v,
                         const std::string& field) -> std::optional<proto::FieldError> {
    if (!v.is_number()) {
      return proto::FieldError{"bad_type", field + " must be a number in [-1, 1]", field};
    }
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < -1 || d > 1) {
      return proto::FieldError{"out_of_range", field + " must be in [-1, 1] (a velocity command)",
                               field};
    }
    return std::nullopt;
  };
  if (axes.is_array()) {
    if (axes.size() != n) {
      return proto::FieldError{
          "bad_length", field_prefix + " must list " + std::to_string(n) + " values for " + arm,
          field_prefix};
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (auto e = value(axes[i], field_prefix + "[" + std::to_string(i) + "]")) return e;
      cmds[i] = axes[i].get<double>();
    }
  } else if (axes.is_object()) {
    for (const auto& [k, v] : axes.items()) {
      std::size_t i = 0;
      while (i < n && target->ctl.spec(i).name != k) ++i;
      if (i == n) {
        std::string list;
        for (std::size_t j = 0; j < n; ++j) list += (j ? ", " : "") + target->ctl.spec(j).name;
        return proto::FieldError{"unknown_axis",
                                 "no axis '" + k + "' on " + arm + "; it has: " + list,
                                 field_prefix + "." + k};
      }
      if (auto e = value(v, field_prefix + "." + k)) return e;
      cmds[i] = v.get<double>();
    }
  } else {
    return proto::FieldError{
        "bad_type", field_prefix + " must be an object of axis velocities or a list", field_prefix};
  }
  target->ctl.command(cmds, clock_.now_mono_ns());
  return std::nullopt;
}

void ManipulatorService::stop_all() {
  const std::lock_guard lock(mu_);
  for (auto& a : arms_) a.ctl.stop_all();
}

json ManipulatorService::state_json() const {
  const std::lock_guard lock(mu_);
  json arms = json::array();
  const auto now = clock_.now_mono_ns();
  for (const auto& a : arms_) {
    json axes = json::array();
    double force = 0;
    for (std::size_t i = 0; i < a.ctl.axis_count(); ++i) {
      const auto& s = a.ctl.status()[i];
      const auto& spec = a.ctl.spec(i);
      json ax = {{"name", s.name},
                 {"kind", kind_name(spec.kind)},
                 {"state", std::string(man::to_string(s.state))},
                 {"position", s.position},
                 {"current_a", s.current_a},
                 {"duty", s.duty}};
      if (spec.kind == man::AxisKind::kContinuous) ax["turns"] = s.turns;
      if (spec.min_position) ax["min"] = *spec.min_position;
      if (spec.max_position) ax["max"] = *spec.max_position;
      axes.push_back(ax);
      if (spec.kind == man::AxisKind::kGripper) force = a.sim->axis(i).jaw_force_n();
    }
    arms.push_back({{"name", a.ctl.name()},
                    {"simulated", a.sim != nullptr},
                    {"stale", a.ctl.input_stale(now)},
                    {"axes", axes},
                    {"jaw_force_n", force}});
  }
  return {{"arms", arms}};
}

}  // namespace scorpion::server::manipulator
