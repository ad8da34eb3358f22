#include "server/tools/UserCommand.hpp"

#include <istream>
#include <ostream>

#include "server/ServerConfig.hpp"
#include "server/auth/AccountStore.hpp"
#include "server/auth/PasswordHasher.hpp"

namespace scorpion::server::tools {

namespace {

constexpr const char* kUsage =
    "usage: scorpion user add NAME --role pilot|manipulator|observer|admin|script "
    "--password-stdin [--config FILE]\n"
    "       scorpion user list [--config FILE]\n"
    "       scorpion user remove NAME [--config FILE]\n";

}  // namespace

int user_command(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
                 std::ostream& err) {
  std::string sub, name, role, config;
  bool password_stdin = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if ((a == "--role" || a == "--config") && !has_value) {
      err << "scorpion user: " << a << " needs a value\n" << kUsage;
      return 2;
    }
    if (a == "--role") {
      role = args[++i];
    } else if (a == "--config") {
      config = args[++i];
    } else if (a == "--password-stdin") {
      password_stdin = true;
    } else if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      err << "scorpion user: unknown option '" << a << "'\n" << kUsage;
      return 2;
    } else if (sub.empty()) {
      sub = a;
    } else if (name.empty()) {
      name = a;
    } else {
      err << "scorpion user: unexpected argument '" << a << "'\n" << kUsage;
      return 2;
    }
  }
  ServerConfig cfg;
  if (!config.empty()) load_config_file(config, cfg);
  auth::AccountStore store(cfg.auth.accounts_file);
  store.load();

  if (sub == "list" && name.empty()) {
    for (const auto& a : store.accounts()) out << a.name << "\t" << to_string(a.role) << "\n";
    return 0;
  }
  if (sub == "remove" && !name.empty()) {
    if (auto why = store.remove(name); !why.empty()) {
      err << "scorpion user remove: " << why << "\n";
      return 1;
    }
    out << "removed '" << name << "' from " << store.path()
        << " (a running scorpiond logs its sessions out at its next start)\n";
    return 0;
  }
  if (sub != "add" || name.empty()) {
    err << "scorpion user: say add NAME, list or remove NAME\n" << kUsage;
    return 2;
  }
  const auto r = auth::role_from_string(role);
  if (!r) {
    err << "scorpion user add: --role '" << role << "' is not known; use one of "
        << auth::role_list() << "\n";
    return 2;
  }
  if (!password_stdin) {
    err << "scorpion user add: give the password on stdin with --password-stdin "
           "(never as an argument)\n";
    return 2;
  }
  std::string password;
  std::getline(in, password);
  if (!password.empty() && password.back() == '\r') password.pop_back();
  if (password.size() < 8) {
    err << "scorpion user add: the password (first line of stdin) needs at least 8 characters\n";
    return 1;
  }
  const auth::PasswordHasher hasher;
  if (auto why = store.add({name, *r, hasher.hash(password)}); !why.empty()) {
    err << "scorpion user add: " << why << "\n";
    return 1;
  }
  out << "added '" << name << "' (" << to_string(*r) << ") to " << store.path() << "\n";
  return 0;
}

}  // namespace scorpion::server::tools
