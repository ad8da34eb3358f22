#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace scorpion::server::tools {

// `scorpion user add|list|remove`: the vehicle's accounts without a browser (scripts, tests,
// the first account on a headless vehicle). The accounts file is auth.accounts_file of the
// --config given (data/accounts.json without one).
//   user add NAME --role pilot|manipulator|observer|admin|script --password-stdin [--config F]
//   user list [--config F]
//   user remove NAME [--config F]
// The password is the first line of stdin (never an argument: it would show in `ps`).
// args[0] is "user".
int user_command(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                 std::ostream& err);

}  // namespace scorpion::server::tools
