#include "server/auth/AuthConfig.hpp"

#include <cmath>
#include <stdexcept>

namespace scorpion::server::auth {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& key, const json& v,
                       const std::string& why) {
  throw std::runtime_error(origin + ": key '" + key + "' has value " + v.dump() + ": " + why);
}

void check_object(const json& body, const std::string& section, const std::string& origin) {
  if (!body.is_object()) fail(origin, section, body, "a section must be an object of keys");
}

double number_in(const json& v, double lo, double hi, const std::string& key,
                 const std::string& origin) {
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
      v.get<double>() > hi) {
    fail(origin, key, v, "must be a number from " + json(lo).dump() + " to " + json(hi).dump());
  }
  return v.get<double>();
}

bool boolean(const json& v, const std::string& key, const std::string& origin) {
  if (!v.is_boolean()) fail(origin, key, v, "must be true or false");
  return v.get<bool>();
}

}  // namespace

void apply_auth_section(const json& body, AuthConfig& cfg, const std::string& origin) {
  check_object(body, "auth", origin);
  for (const auto& [name, v] : body.items()) {
    const std::string key = "auth." + name;
    if (name == "required") {
      cfg.required = boolean(v, key, origin);
    } else if (name == "anonymous_observers") {
      cfg.anonymous_observers = boolean(v, key, origin);
    } else if (name == "accounts_file") {
      if (!v.is_string() || v.get<std::string>().empty()) {
        fail(origin, key, v, "must be a file path (a non-empty string)");
      }
      cfg.accounts_file = v.get<std::string>();
    } else if (name == "session_ttl_s") {
      cfg.session_ttl_s = number_in(v, 60, 30 * 86400.0, key, origin);
    } else {
      fail(origin, key, v, "unknown key (see scorpiond --help-config)");
    }
  }
}

void apply_pilot_section(const json& body, AuthConfig& cfg, const std::string& origin) {
  check_object(body, "pilot", origin);
  for (const auto& [name, v] : body.items()) {
    const std::string key = "pilot." + name;
    if (name == "lease_timeout_s") {
      cfg.lease_timeout_s = number_in(v, 1, 3600, key, origin);
    } else if (name == "request_timeout_s") {
      cfg.request_timeout_s = number_in(v, 1, 3600, key, origin);
    } else {
      fail(origin, key, v, "unknown key (see scorpiond --help-config)");
    }
  }
}

json auth_section_json(const AuthConfig& cfg) {
  return {{"required", cfg.required},
          {"anonymous_observers", cfg.anonymous_observers},
          {"accounts_file", cfg.accounts_file},
          {"session_ttl_s", cfg.session_ttl_s}};
}

json pilot_section_json(const AuthConfig& cfg) {
  return {{"lease_timeout_s", cfg.lease_timeout_s}, {"request_timeout_s", cfg.request_timeout_s}};
}

std::string auth_keys_reference() {
  const AuthConfig d;
  return "  auth.required (boolean, default true)\n"
         "      commands need a login (POST /api/v1/login); false = anyone who reaches the port "
         "may command (benches, tests)\n"
         "  auth.anonymous_observers (boolean, default false)\n"
         "      watching (GET, /ws as observer) without a password; never the pilot\n"
         "  auth.accounts_file (string, default \"" +
         d.accounts_file +
         "\")\n"
         "      the accounts (scorpion user add), JSON, 0600\n"
         "  auth.session_ttl_s (number, 60 to 2592000, default 43200)\n"
         "      how long a login lasts\n"
         "  pilot.lease_timeout_s (number, 1 to 3600, default 30)\n"
         "      a REST pilot lease with no command for this long is free again (the thrusters "
         "go neutral after control.input_timeout_s already); with a request to pilot waiting, a "
         "pilot "
         "silent this long hands the seat to the oldest request\n"
         "  pilot.request_timeout_s (number, 1 to 3600, default 30)\n"
         "      a request to pilot (request_pilot, POST /api/v1/pilot/requests) the pilot has not "
         "answered by then expires\n";
}

}  // namespace scorpion::server::auth
