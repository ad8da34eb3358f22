#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "server/auth/Role.hpp"

namespace scorpion::server::auth {

// What a route or a /ws message needs.
enum class Permission {
  kPublic,       // login, logout, first-run set-up, the API document
  kRead,         // any account; anyone when auth.anonymous_observers
  kCommand,      // moves the vehicle or changes what it does: pilot, admin, script
  kManipulate,   // the manipulator's arms: manipulator, pilot, admin
  kDestructive,  // deletes or reconfigures (recordings, parameters, thrusters, calibration)
};

struct Decision {
  bool allowed = true;
  int http_status = 200;  // 401 without a valid login, 403 when the role may not
  std::string code;       // "unauthenticated" or "forbidden"
  std::string message;    // names the action, the role and what would be allowed
};

// Which role may do what: a pure table over REST routes and /ws message types, the only place
// that decides it. The lease is checked after it (one pilot at a time), not here.
class Authorizer {
 public:
  static Permission rest_permission(std::string_view method, std::string_view path);
  static Permission ws_permission(std::string_view type);
  static bool role_has(Role role, Permission p);
  // who: the logged-in role, or nothing for a request without a valid session.
  static Decision check(std::optional<Role> who, bool anonymous_observers, Permission needed,
                        const std::string& action);
  // Which roles hold a permission, for the messages: "pilot or admin".
  static std::string roles_with(Permission p);
};

}  // namespace scorpion::server::auth
