#include "server/auth/Authorizer.hpp"

#include <array>

#include "server/RestApi.hpp"

namespace scorpion::server::auth {

namespace {

struct RouteRule {
  std::string_view method;  // "*" = every method but GET
  std::string_view pattern;
  Permission needs;
};

// First match wins; a route not listed needs kRead for GET and kCommand otherwise, so a route
// added later is never open by accident.
constexpr std::array<RouteRule, 29> kRoutes{{
    {"POST", "/api/v1/login", Permission::kPublic},
    {"POST", "/api/v1/logout", Permission::kPublic},
    {"GET", "/api/v1/auth", Permission::kPublic},
    {"POST", "/api/v1/setup", Permission::kPublic},
    {"GET", "/api/v1/openapi.json", Permission::kPublic},
    {"POST", "/api/v1/allocation/solve", Permission::kRead},        // a dry run moves nothing
    {"POST", "/api/v1/measure", Permission::kRead},                 // reads a frame, moves nothing
    {"DELETE", "/api/v1/recordings/active", Permission::kCommand},  // stops, deletes nothing
    {"DELETE", "/api/v1/recordings/{name}", Permission::kDestructive},
    {"DELETE", "/api/v1/logs/{dive}", Permission::kDestructive},
    {"DELETE", "/api/v1/logs/{name}", Permission::kDestructive},
    {"PUT", "/api/v1/parameters/{name}", Permission::kDestructive},
    {"PUT", "/api/v1/thrusters/{index}", Permission::kDestructive},
    {"*", "/api/v1/calibration", Permission::kDestructive},
    {"*", "/api/v1/calibration/{name}", Permission::kDestructive},
    {"*", "/api/v1/calibration/{name}/{step}", Permission::kDestructive},
    {"*", "/api/v1/manipulators", Permission::kManipulate},
    {"*", "/api/v1/manipulators/{arm}", Permission::kManipulate},
    {"POST", "/api/v1/users", Permission::kDestructive},
    {"DELETE", "/api/v1/users/{name}", Permission::kDestructive},
    {"DELETE", "/api/v1/detections/counts", Permission::kCommand},
    {"POST", "/api/v1/pilot", Permission::kCommand},
    {"*", "/api/v1/photosphere", Permission::kCommand},  // the pilot's sweep: and the lease
    {"*", "/api/v1/sim/faults/{name}", Permission::kDestructive},   // the instructor: pilot, admin
    {"POST", "/api/v1/alerts/{id}/ack", Permission::kDestructive},  // the pilot's word
    {"GET", "/api/v1/pilot", Permission::kRead},                    // who pilots, who asked
    {"POST", "/api/v1/pilot/requests", Permission::kCommand},       // ask for the seat
    {"POST", "/api/v1/pilot/requests/{id}/grant", Permission::kCommand},  // and the lease
    {"POST", "/api/v1/pilot/requests/{id}/deny", Permission::kCommand},
}};

struct MessageRule {
  std::string_view type;
  Permission needs;
};

constexpr std::array<MessageRule, 23> kMessages{{
    {"hello", Permission::kRead},
    {"hello_pilot", Permission::kCommand},  // a hello with role pilot: the seat, never anonymous
    {"webrtc_start", Permission::kRead},
    {"webrtc_sdp", Permission::kRead},
    {"webrtc_ice", Permission::kRead},
    {"webrtc_stop", Permission::kRead},
    {"input", Permission::kCommand},
    {"arm", Permission::kCommand},
    {"disarm", Permission::kCommand},
    {"set_mode", Permission::kCommand},
    {"release_pilot", Permission::kCommand},
    {"request_pilot", Permission::kCommand},
    {"grant_pilot", Permission::kCommand},  // and the lease, checked after the role
    {"deny_pilot", Permission::kCommand},
    {"set_preprocess", Permission::kCommand},
    {"set_yolo", Permission::kCommand},
    {"set_thruster", Permission::kDestructive},
    {"set_parameter", Permission::kDestructive},
    {"set_fault", Permission::kDestructive},
    {"clear_fault", Permission::kDestructive},
    {"ack_alert", Permission::kDestructive},
    {"start_photosphere", Permission::kCommand},  // and the seat, checked after the role
    {"abort_photosphere", Permission::kCommand},
}};

}  // namespace

Permission Authorizer::rest_permission(std::string_view method, std::string_view path) {
  const std::string p(path);
  for (const auto& r : kRoutes) {
    const bool method_ok = r.method == method || (r.method == "*" && method != "GET");
    if (method_ok && route_matches(std::string(r.pattern), p, nullptr)) return r.needs;
  }
  return method == "GET" || method == "HEAD" ? Permission::kRead : Permission::kCommand;
}

Permission Authorizer::ws_permission(std::string_view type) {
  for (const auto& m : kMessages) {
    if (m.type == type) return m.needs;
  }
  return Permission::kCommand;  // an unknown type is refused by the parser; never open here
}

bool Authorizer::role_has(Role role, Permission p) {
  switch (p) {
    case Permission::kPublic:
    case Permission::kRead:
      return true;
    case Permission::kCommand:
      return role == Role::kPilot || role == Role::kAdmin || role == Role::kScript;
    case Permission::kManipulate:
      return role == Role::kPilot || role == Role::kAdmin || role == Role::kManipulator;
    case Permission::kDestructive:
      return role == Role::kPilot || role == Role::kAdmin;
  }
  return false;
}

std::string Authorizer::roles_with(Permission p) {
  std::string out;
  std::string last;
  for (const auto& [role, name] : kRoleNames) {
    if (!role_has(role, p)) continue;
    if (!last.empty()) out += (out.empty() ? "" : ", ") + last;
    last = std::string(name);
  }
  return out.empty() ? last : out + " or " + last;
}

Decision Authorizer::check(std::optional<Role> who, bool anonymous_observers, Permission needed,
                           const std::string& action) {
  if (needed == Permission::kPublic) return {};
  if (!who) {
    if (needed == Permission::kRead && anonymous_observers) return {};
    return {false, 401, "unauthenticated",
            action +
                " needs a login: POST /api/v1/login {\"name\",\"password\"}, then send "
                "'Authorization: Bearer <token>' (or ?token= on /ws)"};
  }
  if (role_has(*who, needed)) return {};
  return {false, 403, "forbidden",
          "role '" + std::string(to_string(*who)) + "' may not " + action + "; it needs " +
              roles_with(needed)};
}

}  // namespace scorpion::server::auth
