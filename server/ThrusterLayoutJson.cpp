#include "server/ThrusterLayoutJson.hpp"

#include <cmath>
#include <stdexcept>

namespace scorpion::server {

using nlohmann::json;
using vehicle::allocation::ThrusterLayout;
using vehicle::allocation::ThrusterSpec;

namespace {

std::array<double, 3> vec3(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 3)
    throw std::runtime_error(where + ": must be an array of 3 numbers");
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!v[i].is_number()) throw std::runtime_error(where + ": must be an array of 3 numbers");
    out[i] = v[i].get<double>();
  }
  return out;
}

bool flag(const json& t, const char* key, bool fallback, const std::string& where) {
  if (!t.contains(key)) return fallback;
  if (!t[key].is_boolean()) throw std::runtime_error(where + "." + key + ": must be true or false");
  return t[key].get<bool>();
}

}  // namespace

ThrusterLayout thruster_layout_from_json(const json& j, const std::string& origin) {
  const std::string base = origin + ": thrusters";
  if (!j.is_array()) {
    throw std::runtime_error(base +
                             ": must be an array of thrusters in output order (see "
                             "scorpiond --help-config)");
  }
  ThrusterLayout layout;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& t = j[i];
    const std::string where = base + "[" + std::to_string(i) + "]";
    if (!t.is_object()) throw std::runtime_error(where + ": must be an object");
    for (const auto& [key, value] : t.items()) {
      if (key != "name" && key != "position_m" && key != "axis" && key != "reversed" &&
          key != "enabled") {
        throw std::runtime_error(where + "." + key +
                                 ": unknown field (name, position_m, axis, reversed, enabled)");
      }
    }
    for (const char* required : {"position_m", "axis"}) {
      if (!t.contains(required)) throw std::runtime_error(where + "." + required + ": missing");
    }
    ThrusterSpec s;
    s.name = "T" + std::to_string(i + 1);
    if (t.contains("name")) {
      if (!t["name"].is_string()) throw std::runtime_error(where + ".name: must be a string");
      s.name = t["name"].get<std::string>();
    }
    s.position_m = vec3(t["position_m"], where + ".position_m");
    s.axis = vec3(t["axis"], where + ".axis");
    // The config may give any direction; the effectiveness matrix wants a unit vector.
    const double n = std::hypot(s.axis[0], s.axis[1], s.axis[2]);
    if (!(n > 1e-9) || !std::isfinite(n)) {
      throw std::runtime_error(where + ".axis: must be a non-zero direction");
    }
    for (double& a : s.axis) a /= n;
    s.reversed = flag(t, "reversed", false, where);
    s.enabled = flag(t, "enabled", true, where);
    layout.thrusters.push_back(s);
  }
  try {
    layout.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(origin + ": " + e.what());
  }
  return layout;
}

json thruster_layout_json(const ThrusterLayout& layout) {
  json out = json::array();
  for (const auto& t : layout.thrusters) {
    out.push_back({{"name", t.name},
                   {"position_m", t.position_m},
                   {"axis", t.axis},
                   {"reversed", t.reversed},
                   {"enabled", t.enabled}});
  }
  return out;
}

std::string thruster_keys_reference() {
  return "  thrusters[i] (array in output order; replaces the built-in vectored 6-DoF layout)\n"
         "      name (string), position_m ([x, y, z] m, body FRD, required), axis ([x, y, z], "
         "the force on the hull for positive thrust, normalised, required), reversed (bool: a "
         "reversed propeller swaps the forward/reverse limits), enabled (bool, default true)\n";
}

}  // namespace scorpion::server
