#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace scorpion::server::auth {

// The `auth` and `pilot` sections of the configuration.
struct AuthConfig {
  bool required = true;              // auth.required: false = anyone may command (a bench)
  bool anonymous_observers = false;  // auth.anonymous_observers: watch without a password
  std::string accounts_file = "data/accounts.json";  // auth.accounts_file (0600, JSON)
  double session_ttl_s = 12 * 3600;  // auth.session_ttl_s: a login lasts a working day
  // pilot.lease_timeout_s: a lease with no command for this long is free again; separate from
  // input staleness (control.input_timeout_s), which only makes the thrusters neutral.
  double lease_timeout_s = 30;
  // pilot.request_timeout_s: a request to pilot the pilot has not answered by then expires.
  double request_timeout_s = 30;
};

// Applies one section over cfg; throws std::runtime_error naming origin, the key and what is
// allowed (an unknown key is an error, as everywhere in the configuration).
void apply_auth_section(const nlohmann::json& body, AuthConfig& cfg, const std::string& origin);
void apply_pilot_section(const nlohmann::json& body, AuthConfig& cfg, const std::string& origin);
nlohmann::json auth_section_json(const AuthConfig& cfg);
nlohmann::json pilot_section_json(const AuthConfig& cfg);
// Lines for scorpiond --help-config.
std::string auth_keys_reference();

}  // namespace scorpion::server::auth
