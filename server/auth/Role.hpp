#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>

namespace scorpion::server::auth {

// What an account is for. Exactly one pilot drives at a time (the lease decides who); the role
// only says who may ask for it.
enum class Role {
  kPilot,        // drives: takes the lease, arms, modes, thrusters, parameters
  kManipulator,  // the arms only, never the thrusters
  kObserver,     // reads and watches
  kAdmin,        // everything a pilot may do, and the accounts
  kScript,       // REST with a token: commands, but nothing destructive
};

// The one table that parsing, printing and the CLI's help read.
inline constexpr std::array<std::pair<Role, std::string_view>, 5> kRoleNames{{
    {Role::kPilot, "pilot"},
    {Role::kManipulator, "manipulator"},
    {Role::kObserver, "observer"},
    {Role::kAdmin, "admin"},
    {Role::kScript, "script"},
}};

std::string_view to_string(Role r);
std::optional<Role> role_from_string(std::string_view s);
// "pilot|manipulator|observer|admin|script", for help texts and error messages.
std::string_view role_list();

}  // namespace scorpion::server::auth
