#include "server/auth/AuthService.hpp"

#include <boost/asio/post.hpp>

#include "proto/FieldReader.hpp"
#include "proto/ServerMessages.hpp"
#include "server/RestApi.hpp"

namespace scorpion::server::auth {

using nlohmann::json;

namespace {

constexpr std::string_view kCookie = "scorpion_session";
constexpr int kFreeAttempts = 5;  // wrong passwords in a row before each try waits
constexpr std::int64_t kLockoutNs = 30'000'000'000;

Response error(const Request& req, http::status status, const proto::FieldError& e) {
  return json_response(req, status, proto::rest_error(e).dump());
}

// {"name","password"} with both fields checked by name.
bool read_credentials(const Request& req, std::string& name, std::string& password,
                      proto::FieldError& err) {
  const json body = json::parse(req.body(), nullptr, false);
  if (body.is_discarded() || !body.is_object()) {
    err = {"bad_json", "send a JSON object {\"name\": ..., \"password\": ...}", ""};
    return false;
  }
  proto::FieldReader r(body);
  r.string("name", name, true, 64);
  r.string("password", password, true, 1024);
  if (!r.ok()) {
    err = *r.error();
    return false;
  }
  return true;
}

std::string query_token(std::string_view target) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {};
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const auto part = rest.substr(0, amp);
    if (part.substr(0, 6) == "token=") return std::string(part.substr(6));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return {};
}

std::string cookie_token(const Request& req) {
  const auto it = req.find(http::field::cookie);
  if (it == req.end()) return {};
  const std::string_view v(it->value().data(), it->value().size());
  const std::string key = std::string(kCookie) + "=";
  auto at = v.find(key);
  if (at == std::string_view::npos) return {};
  at += key.size();
  return std::string(v.substr(at, v.find(';', at) - at));
}

}  // namespace

AuthService::AuthService(net::any_io_executor network, const vehicle::core::Clock& clock,
                         AuthConfig cfg, PasswordHasher hasher)
    : network_(std::move(network)),
      clock_(clock),
      cfg_(std::move(cfg)),
      hasher_(hasher),
      accounts_(cfg_.accounts_file),
      sessions_(clock, cfg_.session_ttl_s) {
  if (cfg_.required) accounts_.load();
}

AuthService::~AuthService() {
  hashing_.join();
}

std::string AuthService::token_of(const Request& req) {
  const auto it = req.find(http::field::authorization);
  if (it != req.end()) {
    const std::string_view v(it->value().data(), it->value().size());
    if (v.substr(0, 7) == "Bearer ") return std::string(v.substr(7));
  }
  if (auto t = query_token(std::string_view(req.target().data(), req.target().size()));
      !t.empty()) {
    return t;
  }
  return cookie_token(req);
}

std::optional<Session> AuthService::session_of(const Request& req) {
  return sessions_.find(token_of(req));
}

Decision AuthService::check_ws(std::optional<Role> who, std::string_view type) const {
  if (!cfg_.required) return {};
  return Authorizer::check(who, cfg_.anonymous_observers, Authorizer::ws_permission(type),
                           type == "hello_pilot" ? std::string("take the pilot's seat")
                                                 : "send '" + std::string(type) + "'");
}

std::optional<Response> AuthService::refuse(const Request& req, const std::string& path) {
  if (!cfg_.required) return std::nullopt;
  const std::string method(req.method_string());
  auto s = session_of(req);
  const auto d =
      Authorizer::check(s ? std::optional<Role>(s->role) : std::nullopt, cfg_.anonymous_observers,
                        Authorizer::rest_permission(method, path), method + " " + path);
  if (d.allowed) return std::nullopt;
  auto res =
      error(req, static_cast<http::status>(d.http_status), {d.code, d.message, "Authorization"});
  if (d.http_status == 401) res.set(http::field::www_authenticate, "Bearer realm=\"scorpiond\"");
  return res;
}

std::string AuthService::throttled(const std::string& name) const {
  const auto it = failures_.find(name);
  if (it == failures_.end() || it->second.until_ns <= clock_.now_mono_ns()) return {};
  const auto wait_s = (it->second.until_ns - clock_.now_mono_ns()) / 1'000'000'000 + 1;
  return "too many wrong passwords for '" + name + "'; try again in " + std::to_string(wait_s) +
         " s";
}

bool AuthService::handle(const Request& req, const std::string& path, Respond& respond) {
  const std::string method(req.method_string());
  if (path == "/api/v1/auth" && method == "GET") {
    json out = {{"required", cfg_.required},
                {"anonymous_observers", cfg_.anonymous_observers},
                {"setup_needed", cfg_.required && accounts_.empty()}};
    if (auto s = session_of(req)) {
      out["session"] = {{"name", s->name},
                        {"role", std::string(to_string(s->role))},
                        {"expires_utc_us", s->expires_utc_us}};
    }
    respond(json_response(req, http::status::ok, out.dump()));
    return true;
  }
  if (path == "/api/v1/login" && method == "POST") {
    login(req, std::move(respond));
    return true;
  }
  if (path == "/api/v1/logout" && method == "POST") {
    const bool was = sessions_.revoke(token_of(req));
    auto res = json_response(req, http::status::ok, json{{"logged_out", was}}.dump());
    res.set(http::field::set_cookie,
            std::string(kCookie) + "=; Path=/; Max-Age=0; SameSite=Strict");
    respond(std::move(res));
    return true;
  }
  if (path == "/api/v1/setup" && method == "POST") {
    setup(req, std::move(respond));
    return true;
  }
  return false;
}

void AuthService::login(const Request& req, Respond respond) {
  if (!cfg_.required) {
    respond(error(req, http::status::conflict,
                  {"auth_off", "auth.required is false on this vehicle: no login is needed", ""}));
    return;
  }
  std::string name, password;
  proto::FieldError err;
  if (!read_credentials(req, name, password, err)) {
    respond(error(req, http::status::bad_request, err));
    return;
  }
  if (auto why = throttled(name); !why.empty()) {
    respond(error(req, http::status::too_many_requests, {"throttled", why, "name"}));
    return;
  }
  const auto account = accounts_.find(name);
  // An unknown name costs a hash too, so the time taken does not tell which names exist.
  const std::string hash = account ? account->password_hash : std::string();
  net::post(hashing_, [this, req, name, password, hash, account, respond = std::move(respond)] {
    const bool ok = account && PasswordHasher::verify(hash, password);
    if (!account) (void)hasher_.hash(password);
    net::post(network_, [this, req, name, ok, account, respond] {
      if (!ok) {
        auto& f = failures_[name];
        if (++f.count >= kFreeAttempts) f.until_ns = clock_.now_mono_ns() + kLockoutNs;
        respond(error(req, http::status::unauthorized,
                      {"bad_credentials", "wrong name or password", "password"}));
        return;
      }
      failures_.erase(name);
      const auto s = sessions_.issue(account->name, account->role);
      const json out = {{"token", s.token},
                        {"name", s.name},
                        {"role", std::string(to_string(s.role))},
                        {"expires_utc_us", s.expires_utc_us},
                        {"expires_in_s", cfg_.session_ttl_s}};
      auto res = json_response(req, http::status::ok, out.dump());
      res.set(http::field::set_cookie, std::string(kCookie) + "=" + s.token +
                                           "; Path=/; HttpOnly; SameSite=Strict; Max-Age=" +
                                           std::to_string(static_cast<long>(cfg_.session_ttl_s)));
      respond(std::move(res));
    });
  });
}

void AuthService::setup(const Request& req, Respond respond) {
  if (!cfg_.required || !accounts_.empty() || setup_running_) {
    respond(error(req, http::status::conflict,
                  {"setup_done",
                   "the first account exists already: log in, and add accounts with "
                   "'scorpion user add'",
                   ""}));
    return;
  }
  std::string name, password;
  proto::FieldError err;
  if (!read_credentials(req, name, password, err)) {
    respond(error(req, http::status::bad_request, err));
    return;
  }
  if (auto why = AccountStore::check_name(name); !why.empty()) {
    respond(error(req, http::status::bad_request, {"bad_name", why, "name"}));
    return;
  }
  if (password.size() < 8) {
    respond(error(req, http::status::bad_request,
                  {"weak_password", "the password needs at least 8 characters", "password"}));
    return;
  }
  // Only the first request may create the admin: later ones are refused while it hashes.
  setup_running_ = true;
  net::post(hashing_, [this, req, name, password, respond = std::move(respond)] {
    std::string hash = hasher_.hash(password);
    net::post(network_, [this, req, name, hash, respond] {
      const auto why = accounts_.add({name, Role::kAdmin, hash});
      if (!why.empty()) {
        setup_running_ = false;
        respond(error(req, http::status::internal_server_error, {"not_saved", why, ""}));
        return;
      }
      const auto s = sessions_.issue(name, Role::kAdmin);
      auto res = json_response(req, http::status::ok,
                               json{{"token", s.token},
                                    {"name", name},
                                    {"role", "admin"},
                                    {"expires_utc_us", s.expires_utc_us}}
                                   .dump());
      res.set(http::field::set_cookie,
              std::string(kCookie) + "=" + s.token + "; Path=/; HttpOnly; SameSite=Strict");
      respond(std::move(res));
    });
  });
}

}  // namespace scorpion::server::auth
