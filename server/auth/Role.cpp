#include "server/auth/Role.hpp"

namespace scorpion::server::auth {

std::string_view to_string(Role r) {
  for (const auto& [role, name] : kRoleNames) {
    if (role == r) return name;
  }
  return "unknown";
}

std::optional<Role> role_from_string(std::string_view s) {
  for (const auto& [role, name] : kRoleNames) {
    if (name == s) return role;
  }
  return std::nullopt;
}

std::string_view role_list() {
  return "pilot|manipulator|observer|admin|script";
}

}  // namespace scorpion::server::auth
