#include "server/Server.hpp"

#include <iostream>

#include "proto/ServerMessages.hpp"
#include "server/HttpSession.hpp"
#include "server/WsSession.hpp"

// Where Debian's libjs-janus-gateway puts janus.js (the console's "watch via topside server").
constexpr const char* kJanusJsDir = "/usr/share/javascript/janus-gateway";
constexpr std::string_view kJanusJsPrefix = "/vendor/janus-gateway";
// three.js (npm, web/package.json) for the photosphere viewer.
constexpr std::string_view kThreeJsPrefix = "/vendor/three";

#ifndef SCORPION_WEB_ROOT
#define SCORPION_WEB_ROOT "web"
#endif

namespace scorpion::server {

namespace {

// The addresses ICE offers, from the configuration and the machine's interfaces.
std::vector<std::string> ice_addresses(const ServerConfig& cfg) {
  vehicle::media::webrtc::IcePolicy p;
  p.always_loopback = cfg.webrtc_ice_loopback == "always";
  const std::string& list = cfg.webrtc_ice_addresses;
  for (std::size_t pos = 0; pos < list.size();) {
    const auto comma = std::min(list.find(',', pos), list.size());
    std::string a = list.substr(pos, comma - pos);
    a.erase(0, a.find_first_not_of(' '));
    a.erase(a.find_last_not_of(' ') + 1);
    if (!a.empty()) p.fixed.push_back(a);
    pos = comma + 1;
  }
  return select_ice_addresses(vehicle::media::webrtc::list_interfaces(), p);
}

}  // namespace

Server::Server(net::io_context& ioc, const ServerConfig& cfg, vehicle::control::ControlLoop& loop,
               const vehicle::core::Clock& clock)
    : ioc_(ioc),
      cfg_(cfg),
      acceptor_(net::make_strand(ioc)),
      gateway_(ioc, loop, clock, cfg),
      hub_(ioc, gateway_, cfg.telemetry_hz),
      handover_(ioc, gateway_, hub_, cfg.auth.request_timeout_s),
      cameras_(clock, ice_addresses(cfg), cfg.webrtc_test_camera),
      video_(ioc, hub_, gateway_, clock, cameras_, cfg.calibration_dir),
      perception_(ioc, hub_, cameras_),
      webrtc_(ioc, cameras_),
      recordings_(ioc, cameras_, gateway_, cfg.recording_dir,
                  [this](std::shared_ptr<recording::DetectionLog> log) {
                    perception_.set_detection_log(std::move(log));
                  }),
      auth_(ioc.get_executor(), clock, cfg.auth),
      manipulators_(clock, cfg.backend == vehicle::backend::BackendKind::kSim),
      faults_(ioc, gateway_, hub_, video_, cfg),
      janus_(cameras_, clock, cfg.janus),
      photosphere_(ioc, gateway_, hub_, cameras_, cfg),
      missionlog_(ioc, gateway_, cfg),
      rest_(gateway_, hub_, cfg, &video_, &webrtc_, &recordings_, &perception_),
      files_(cfg.web_root.empty() ? std::string(SCORPION_WEB_ROOT) : cfg.web_root),
      janus_js_(kJanusJsDir),
      three_js_(files_.root() + "/node_modules/three/build") {
  rest_.set_manipulators(&manipulators_);
  hub_.set_manipulators(&manipulators_);
  rest_.set_faults(&faults_);
  hub_.set_faults(&faults_);
  rest_.set_auth(&auth_);
  hub_.set_handover(&handover_);
  rest_.set_handover(&handover_);
  rest_.set_janus(&janus_);
  rest_.set_photosphere(&photosphere_);
  rest_.set_missionlog(&missionlog_);
  hub_.set_photosphere(&photosphere_);
}

void Server::start() {
  error_code ec;
  const auto addr = net::ip::make_address(cfg_.listen, ec);
  if (ec) {
    throw std::runtime_error("server.listen: '" + cfg_.listen +
                             "' is not an IP address; use e.g. 127.0.0.1 or 0.0.0.0");
  }
  const tcp::endpoint ep(addr, static_cast<unsigned short>(cfg_.port));
  auto fail = [&](const char* what) {
    throw std::runtime_error(std::string("cannot ") + what + " " + cfg_.listen + ":" +
                             std::to_string(cfg_.port) + ": " + ec.message() +
                             " (is another scorpiond running? try --port 0)");
  };
  acceptor_.open(ep.protocol(), ec);
  if (ec) fail("open a socket for");
  acceptor_.set_option(net::socket_base::reuse_address(true), ec);
  acceptor_.bind(ep, ec);
  if (ec) fail("listen on");
  acceptor_.listen(net::socket_base::max_listen_connections, ec);
  if (ec) fail("listen on");
  port_ = acceptor_.local_endpoint().port();
  gateway_.start();
  hub_.start();
  missionlog_.start();
  manipulators_.start();
  handover_.start();
  do_accept();
}

void Server::shutdown() {
  error_code ec;
  acceptor_.close(ec);
  hub_.stop();
  hub_.close_all();
  for (auto& w : http_) {
    if (auto s = w.lock()) s->shutdown();
  }
  http_.clear();
  recordings_.stop_downloads();
  // Peers and recordings branch off the cameras: they go while the cameras still play.
  webrtc_.close_all();
  janus_.stop();        // its mountpoints destroyed, then its pushes off the cameras
  photosphere_.stop();  // a running sweep aborted, the stitch in progress finished
  perception_.stop();
  manipulators_.stop();
  handover_.stop();
  missionlog_.stop();  // the dive in progress written and synced
  cameras_.end_streams();
  video_.stop();
  gateway_.stop();
}

void Server::start_http(tcp::socket socket) {
  auto s = std::make_shared<HttpSession>(std::move(socket), *this);
  std::erase_if(http_, [](const auto& w) { return w.expired(); });
  http_.push_back(s);
  s->run();
}

void Server::do_accept() {
  acceptor_.async_accept(net::make_strand(ioc_), [this](error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) {
      socket.set_option(tcp::no_delay(true), ec);
      start_http(std::move(socket));
    }
    do_accept();
  });
}

void Server::handle_http(const Request& req, RestApi::Respond respond) {
  const std::string_view target(req.target().data(), req.target().size());
  if (target.substr(0, 8) == "/api/v1/" || target == "/api/v1") {
    const std::string path(target.substr(0, target.find('?')));
    if (auth_.handle(req, path, respond)) return;
    if (auto refused = auth_.refuse(req, path)) {
      respond(std::move(*refused));
      return;
    }
    rest_.handle(req, std::move(respond));
    return;
  }
  if (target.substr(0, 7) == "/video/") {
    video_.handle_http(req, std::move(respond));
    return;
  }
  if (target.substr(0, kJanusJsPrefix.size() + 1) == std::string(kJanusJsPrefix) + "/") {
    Request r = req;
    r.target(std::string(target.substr(kJanusJsPrefix.size())));
    Response res = janus_js_.serve(r);
    if (res.result() == http::status::not_found) {
      res.body() = "not found: " + std::string(target) +
                   " (install Debian's libjs-janus-gateway: apt-get install libjs-janus-gateway)\n";
      res.prepare_payload();
    }
    respond(std::move(res));
    return;
  }
  if (target.substr(0, kThreeJsPrefix.size() + 1) == std::string(kThreeJsPrefix) + "/") {
    Request r = req;
    r.target(std::string(target.substr(kThreeJsPrefix.size())));
    Response res = three_js_.serve(r);
    if (res.result() == http::status::not_found) {
      res.body() = "not found: " + std::string(target) +
                   " (install the console's npm packages: cd web && npm ci)\n";
      res.prepare_payload();
    }
    respond(std::move(res));
    return;
  }
  respond(files_.serve(req));
}

void Server::start_stream(tcp::socket socket, const Request& req) {
  if (!recording::RecordingService::is_download_request(req)) {
    video_.start_stream(std::move(socket), req);
    return;
  }
  // A keep-alive connection goes back to HTTP once the file is sent.
  recordings_.start_download(std::move(socket), req,
                             [this](tcp::socket s) { start_http(std::move(s)); });
}

std::optional<Response> Server::refuse(const Request& req) {
  const std::string_view target(req.target().data(), req.target().size());
  const std::string path(target.substr(0, target.find('?')));
  if (hub_.tether_down() && websocket::is_upgrade(req) && path == "/ws") {
    Response r = json_response(
        req, http::status::service_unavailable,
        proto::rest_error(
            {"tether_down", hub_.tether_reason() + "; the console reconnects when it is back", ""})
            .dump());
    r.set(http::field::retry_after, "1");
    return r;
  }
  return auth_.refuse(req, path);
}

std::optional<Response> Server::refuse_websocket(const Request& req) const {
  const auto open = hub_.size();
  if (open < static_cast<std::size_t>(cfg_.max_clients)) return std::nullopt;
  auto res = json_response(
      req, http::status::service_unavailable,
      proto::rest_error({"too_many_clients",
                         std::to_string(open) +
                             " WebSocket clients are connected, the most this vehicle takes "
                             "(server.max_clients " +
                             std::to_string(cfg_.max_clients) +
                             "); close a console or raise the limit, then connect again",
                         ""})
          .dump());
  res.set(http::field::retry_after, "5");
  res.keep_alive(false);
  return res;
}

void Server::start_websocket(tcp::socket socket, Request req) {
  error_code ec;
  const auto remote = socket.remote_endpoint(ec);
  const std::string peer =
      ec ? "unknown" : remote.address().to_string() + ":" + std::to_string(remote.port());
  auto session = std::make_shared<WsSession>(std::move(socket), hub_, gateway_, cfg_,
                                             next_session_++, peer, &webrtc_, &perception_);
  // The account behind the upgrade (token or cookie), checked again per message.
  const auto account = auth_.session_of(req);
  session->set_account(&auth_, account ? std::optional<auth::Role>(account->role) : std::nullopt,
                       account ? account->name : std::string());
  session->run(std::move(req));
}

}  // namespace scorpion::server
