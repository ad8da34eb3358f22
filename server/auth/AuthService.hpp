#pragma once

#include <boost/asio/thread_pool.hpp>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "server/Net.hpp"
#include "server/auth/AccountStore.hpp"
#include "server/auth/AuthConfig.hpp"
#include "server/auth/Authorizer.hpp"
#include "server/auth/PasswordHasher.hpp"
#include "server/auth/SessionTokens.hpp"

namespace scorpion::server::auth {

// Logins and who is asking, for the network thread: the REST routes /login, /logout, /auth and
// /setup (the first admin while no account exists), and the check of every other request
// against the Authorizer. Password hashing (~0.1 s) runs on a thread of its own, never on the
// network thread. With auth.required false every request is let through, as before accounts.
class AuthService {
 public:
  using Respond = std::function<void(Response)>;

  // Loads the accounts file; throws std::runtime_error naming it when it is unreadable.
  AuthService(net::any_io_executor network, const vehicle::core::Clock& clock, AuthConfig cfg,
              PasswordHasher hasher = PasswordHasher());
  ~AuthService();
  AuthService(const AuthService&) = delete;
  AuthService& operator=(const AuthService&) = delete;

  [[nodiscard]] bool required() const { return cfg_.required; }
  // Answers the auth routes; false for any other path.
  bool handle(const Request& req, const std::string& path, Respond& respond);
  // A refusal (401/403 naming the reason) for a request the caller's role may not make.
  [[nodiscard]] std::optional<Response> refuse(const Request& req, const std::string& path);
  // The same for a /ws message type from a session logged in as who.
  [[nodiscard]] Decision check_ws(std::optional<Role> who, std::string_view type) const;
  // The session of a request: Authorization: Bearer, ?token= or the console's cookie.
  [[nodiscard]] std::optional<Session> session_of(const Request& req);
  static std::string token_of(const Request& req);

 private:
  void login(const Request& req, Respond respond);
  void setup(const Request& req, Respond respond);
  // "" or why this name may not try again yet (too many wrong passwords in a row).
  std::string throttled(const std::string& name) const;

  net::any_io_executor network_;
  const vehicle::core::Clock& clock_;
  AuthConfig cfg_;
  PasswordHasher hasher_;
  AccountStore accounts_;
  SessionTokens sessions_;
  bool setup_running_ = false;
  struct Failures {
    int count = 0;
    std::int64_t until_ns = 0;
  };
  std::map<std::string, Failures> failures_;
  // Last: joined first when the service goes, before anything a hashing job refers to.
  net::thread_pool hashing_{1};
};

}  // namespace scorpion::server::auth
