#include "server/RestApi.hpp"

#include <charconv>
#include <cmath>

#include "proto/ClientMessages.hpp"
#include "proto/EmbeddedDocuments.hpp"
#include "proto/ServerMessages.hpp"
#include "server/PilotHandover.hpp"
#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"
#include "server/auth/AuthService.hpp"
#include "server/faults/FaultService.hpp"
#include "server/janus/JanusService.hpp"
#include "server/manipulator/ManipulatorService.hpp"
#include "server/perception/PerceptionService.hpp"
#include "server/photosphere/PhotosphereService.hpp"
#include "server/recording/RecordingService.hpp"
#include "server/video/VideoService.hpp"
#include "server/webrtc/WebRtcService.hpp"

namespace scorpion::server {

using nlohmann::json;
using vehicle::control::ControlCommand;
using vehicle::control::ControlEvent;

Response json_response(const Request& req, http::status status, const std::string& body) {
  Response res{status, req.version()};
  res.set(http::field::server, "scorpiond");
  res.set(http::field::content_type, "application/json");
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(req.keep_alive());
  res.body() = body;
  res.prepare_payload();
  return res;
}

std::string bearer_token(const Request& req) {
  const auto it = req.find(http::field::authorization);
  if (it == req.end()) return {};
  const std::string_view v(it->value().data(), it->value().size());
  constexpr std::string_view kBearer = "Bearer ";
  if (v.substr(0, kBearer.size()) != kBearer) return {};
  return std::string(v.substr(kBearer.size()));
}

namespace {

constexpr std::string_view kPrefix = "/api/v1";

Response error_response(const Request& req, http::status status, const proto::FieldError& e) {
  return json_response(req, status, proto::rest_error(e).dump());
}

// Parses the body as a JSON object (an empty body counts as {}).
bool parse_body(const Request& req, json& out, proto::FieldError& err) {
  if (req.body().empty()) {
    out = json::object();
    return true;
  }
  out = json::parse(req.body(), nullptr, false);
  if (out.is_discarded()) {
    err = {"bad_json", "the request body is not valid JSON", ""};
    return false;
  }
  if (!out.is_object()) {
    err = {"bad_type", "the request body must be a JSON object, got " + proto::json_type_name(out),
           ""};
    return false;
  }
  return true;
}

http::status status_for(std::string_view code) {
  if (code == "busy" || code == "timeout") return http::status::service_unavailable;
  return http::status::conflict;  // arm_refused, mode_refused: the request clashes with the state
}

// The control loop's refusal of a command, as the error every command route answers with.
Response refusal_response(const Request& req, const ControlEvent& e) {
  return error_response(req, status_for(e.code_str()),
                        {std::string(e.code_str()), std::string(e.message_str()), ""});
}

// A request id from the path: a positive integer, else nothing.
std::optional<std::uint64_t> request_id(const std::string& text) {
  std::uint64_t id = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || p != text.data() + text.size() || id == 0) return std::nullopt;
  return id;
}

Response unknown_request(const Request& req, const std::string& id) {
  return error_response(
      req, http::status::not_found,
      {"not_found",
       "no request to pilot '" + id + "'; GET /api/v1/pilot lists the waiting ones with their ids",
       "id"});
}

Response no_handover(const Request& req) {
  return error_response(req, http::status::service_unavailable,
                        {"unavailable", "this server takes no requests to pilot", ""});
}

}  // namespace

bool route_matches(const std::string& pattern, const std::string& path, std::string* param) {
  std::size_t i = 0, j = 0;
  while (i < pattern.size() && j < path.size()) {
    if (pattern[i] == '{') {
      const auto close = pattern.find('}', i);
      const auto slash = path.find('/', j);
      const std::string segment = path.substr(j, slash == std::string::npos ? slash : slash - j);
      if (segment.empty() || close == std::string::npos) return false;
      if (param != nullptr) *param = segment;
      i = close + 1;
      j += segment.size();
      continue;
    }
    if (pattern[i] != path[j]) return false;
    ++i;
    ++j;
  }
  return i == pattern.size() && j == path.size();
}

RestApi::RestApi(VehicleGateway& gateway, WsHub& hub, const ServerConfig& cfg,
                 video::VideoService* video, webrtc::WebRtcService* webrtc,
                 recording::RecordingService* recordings, perception::PerceptionService* perception)
    : gateway_(gateway),
      hub_(hub),
      video_(video),
      webrtc_(webrtc),
      recordings_(recordings),
      perception_(perception),
      dry_run_(cfg.thrusters, cfg.allocation) {}

void RestApi::solve_allocation(const Request& req, const json& body, const Respond& respond) {
  proto::FieldReader r(body);
  const auto* w = r.array("wrench", true, 6);
  vehicle::allocation::Wrench tau;
  if (r.ok() && w->size() != 6) {
    r.fail("out_of_range", "wrench", "field 'wrench' must have 6 numbers: X Y Z (N), K M N (N m)");
  }
  for (std::size_t k = 0; r.ok() && k < 6; ++k) {
    const std::string field = "wrench[" + std::to_string(k) + "]";
    const auto& v = (*w)[k];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > 1e4) {
      r.fail(v.is_number() ? "out_of_range" : "bad_type", field,
             "field '" + field + "' must be a number within +-10000 (N or N m)");
    } else {
      tau[static_cast<int>(k)] = v.get<double>();
    }
  }
  if (!r.ok()) {
    respond(error_response(req, http::status::bad_request, *r.error()));
    return;
  }
  // The same budget as the running loop (a parameter).
  dry_run_.set_current_budget_a(gateway_.parameters().config().allocation.current_budget_a);
  const auto& res = dry_run_.dry_run(tau);
  json thrusters = json::array();
  for (int i = 0; i < res.thruster_count; ++i) {
    thrusters.push_back({{"thrust_n", res.thrust_n[i]},
                         {"command_n", res.command_n[i]},
                         {"pwm_us", res.pwm_us[i]},
                         {"current_a", res.current_a[i]},
                         {"saturated", res.saturated[static_cast<std::size_t>(i)]}});
  }
  json demand = json::array(), achieved = json::array();
  for (int k = 0; k < 6; ++k) {
    demand.push_back(tau[k]);
    achieved.push_back(res.tau_achieved[k]);
  }
  const json out = {{"thrusters", thrusters},
                    {"demand", demand},
                    {"achieved", achieved},
                    {"total_current_a", res.total_current_a},
                    {"current_limited", res.current_limited},
                    {"angle_deg", res.angle_rad * 180.0 / 3.141592653589793},
                    {"weighted_error", res.weighted_error},
                    {"status", vehicle::allocation::to_string(res.status)}};
  respond(json_response(req, http::status::ok, out.dump()));
}

void RestApi::put_thruster(const Request& req, const std::string& index, const json& body,
                           Respond respond) {
  long long i = -1;
  const auto [p, ec] = std::from_chars(index.data(), index.data() + index.size(), i);
  if (ec != std::errc() || p != index.data() + index.size()) i = -1;
  std::optional<proto::FieldError> err = gateway_.thrusters().check_index(i, "index");
  if (err) {
    // A path naming no thruster is a resource that does not exist.
    err->code = "not_found";
    err->message = "no thruster '" + index + "': " + err->message;
  }
  proto::FieldReader r(body);
  bool enabled = true;
  if (!err && !r.boolean("enabled", enabled, true)) err = r.error();
  if (err) {
    respond(error_response(
        req, err->field == "index" ? http::status::not_found : http::status::bad_request, *err));
    return;
  }
  gateway_.lease().input_received(gateway_.clock().now_mono_ns());
  const int t = static_cast<int>(i);
  gateway_.set_thruster(
      t, enabled, [this, req, t, enabled, respond = std::move(respond)](const ControlEvent& e) {
        if (!e.ok) {
          respond(refusal_response(req, e));
          return;
        }
        vehicle::control::ControlSnapshot s;
        gateway_.snapshot(s);
        json out = gateway_.thrusters().describe(s, t, enabled);
        out["thruster"] = out["thrusters"][static_cast<std::size_t>(t)];
        respond(json_response(req, http::status::ok, out.dump()));
      });
}

void RestApi::put_parameter(const Request& req, const std::string& name, const json& body,
                            Respond respond) {
  if (!ParameterTable::known(name)) {
    respond(error_response(
        req, http::status::not_found,
        {"not_found", "no parameter '" + name + "'; GET /api/v1/parameters lists them", "name"}));
    return;
  }
  if (!body.contains("value")) {
    respond(error_response(
        req, http::status::bad_request,
        {"missing_field", "field 'value' is missing: send {\"value\": <number>}", "value"}));
    return;
  }
  gateway_.lease().input_received(gateway_.clock().now_mono_ns());
  gateway_.set_parameter(
      name, body["value"], "value",
      [this, req, name, respond = std::move(respond)](const std::optional<proto::FieldError>& err,
                                                      const json& saved) {
        if (err) {
          const bool refused = err->code == "busy" || err->code == "timeout";
          respond(error_response(
              req, refused ? http::status::service_unavailable : http::status::bad_request, *err));
          return;
        }
        const json out = {{"parameter", gateway_.parameters().row(name)}, {"persisted", saved}};
        respond(json_response(req, http::status::ok, out.dump()));
      });
}

bool RestApi::claimant(const Request& req, const json& body, const Respond& respond,
                       std::string& name, std::string& token) {
  proto::FieldReader r(body);
  r.string("name", name, false, 64);
  if (!r.ok()) {
    respond(error_response(req, http::status::bad_request, *r.error()));
    return false;
  }
  if (name.empty()) name = "rest-client";
  if (auth_ != nullptr && auth_->required()) {  // the gate let only a logged-in session here
    if (const auto s = auth_->session_of(req)) {
      token = s->token;
      name = s->name;
    }
  }
  return true;
}

void RestApi::request_pilot(const Request& req, const json& body, const Respond& respond) {
  // The lease, once granted, is held with this token: the login's; without auth the one an
  // earlier request answered (asking again renews that request), or a new one.
  std::string name;
  std::string token = bearer_token(req);
  if (!claimant(req, body, respond, name, token)) return;
  if (token.empty()) token = PilotLease::new_token();
  const auto asked = handover_->request(0, token, name);
  if (asked.error) {
    const bool full = asked.error->code == "too_many_requests";
    respond(error_response(req, full ? http::status::too_many_requests : http::status::conflict,
                           *asked.error));
    return;
  }
  json out = handover_->lease_json();
  out["request"] = *handover_->request_json(asked.request.id);
  out["token"] = token;
  out["input_timeout_s"] = gateway_.input_timeout_s();
  respond(
      json_response(req, asked.granted ? http::status::ok : http::status::accepted, out.dump()));
}

void RestApi::answer_request(const Request& req, const std::string& id, bool grant,
                             const Respond& respond) {
  const auto n = request_id(id);
  if (!n) {
    respond(unknown_request(req, id));
    return;
  }
  const std::string by = gateway_.lease().info().name;
  if (auto e = handover_->answer(*n, grant, by)) {
    respond(error_response(req, http::status::not_found, *e));
    return;
  }
  json out = handover_->lease_json();
  out["request"] = *handover_->request_json(*n);
  respond(json_response(req, http::status::ok, out.dump()));
}

const std::vector<RestApi::Route>& RestApi::routes() {
  static const std::vector<Route> r = {
      {"GET", "/api/v1/state"},
      {"GET", "/api/v1/telemetry"},
      {"GET", "/api/v1/alerts"},
      {"GET", "/api/v1/config"},
      {"GET", "/api/v1/openapi.json"},
      {"POST", "/api/v1/pilot"},
      {"DELETE", "/api/v1/pilot"},
      {"GET", "/api/v1/pilot"},
      {"POST", "/api/v1/pilot/requests"},
      {"GET", "/api/v1/pilot/requests/{id}"},
      {"POST", "/api/v1/pilot/requests/{id}/grant"},
      {"POST", "/api/v1/pilot/requests/{id}/deny"},
      {"POST", "/api/v1/arm"},
      {"POST", "/api/v1/disarm"},
      {"PUT", "/api/v1/mode"},
      {"POST", "/api/v1/input"},
      {"POST", "/api/v1/allocation/solve"},
      {"GET", "/api/v1/thrusters"},
      {"PUT", "/api/v1/thrusters/{index}"},
      {"GET", "/api/v1/parameters"},
      {"PUT", "/api/v1/parameters/{name}"},
      // Cameras (server/video): one block.
      {"GET", "/api/v1/cameras"},
      {"GET", "/api/v1/cameras/{id}"},
      {"GET", "/api/v1/cameras/{id}/stats"},
      {"POST", "/api/v1/measure"},
      // Video out (server/webrtc, server/recording): answered in their own block of handle().
      {"GET", "/api/v1/webrtc"},
      {"GET", "/api/v1/janus"},
      {"GET", "/api/v1/recordings"},
      {"POST", "/api/v1/recordings"},
      {"DELETE", "/api/v1/recordings/active"},
      {"GET", "/api/v1/recordings/{name}"},
      {"DELETE", "/api/v1/recordings/{name}"},
      // Perception (server/perception): answered by PerceptionService::handle.
      {"GET", "/api/v1/perception"},
      {"PUT", "/api/v1/perception/{camera}/preprocess"},
      {"PUT", "/api/v1/perception/{camera}/yolo"},
      // Perception (server/perception): answered in its own block of handle().
      {"GET", "/api/v1/detections/counts"},
      {"DELETE", "/api/v1/detections/counts"},
      {"GET", "/api/v1/detections/{camera}"},
      // Accounts (server/auth): answered by AuthService before a request reaches handle().
      {"POST", "/api/v1/login"},
      {"POST", "/api/v1/logout"},
      {"GET", "/api/v1/auth"},
      {"POST", "/api/v1/setup"},
      // Manipulators (server/manipulator): answered in their own block of handle().
      {"GET", "/api/v1/manipulators"},
      {"POST", "/api/v1/manipulators/{arm}"},
      // The simulator's faults (server/faults): answered by FaultService::handle.
      {"GET", "/api/v1/sim/faults"},
      {"PUT", "/api/v1/sim/faults/{name}"},
      {"DELETE", "/api/v1/sim/faults/{name}"},
      // Alerts (server/alerts through the gateway): the pilot's acknowledgement.
      {"POST", "/api/v1/alerts/{id}/ack"},
      // The photosphere (server/photosphere): answered by PhotosphereService::handle.
      {"GET", "/api/v1/photosphere"},
      {"POST", "/api/v1/photosphere"},
      {"DELETE", "/api/v1/photosphere"},
      {"GET", "/api/v1/photospheres"},
      {"GET", "/api/v1/photospheres/{id}.jpg"},
  };
  return r;
}

void RestApi::handle(const Request& req, Respond respond) {
  std::string path(req.target());
  if (const auto q = path.find('?'); q != std::string::npos) path.resize(q);
  const std::string method(req.method_string());

  // Video out: WebRTC peers and recordings answer for their own paths (and path parameters).
  if (path == "/api/v1/webrtc" && webrtc_ != nullptr && method == "GET") {
    respond(json_response(req, http::status::ok, webrtc_->status_json().dump()));
    return;
  }
  if (path == "/api/v1/janus" && method == "GET") {
    const auto body = janus_ != nullptr ? janus_->status_json() : json{{"configured", false}};
    respond(json_response(req, http::status::ok, body.dump()));
    return;
  }
  if (recordings_ != nullptr && recordings_->handle(req, path, respond)) return;
  if (path == "/api/v1/detections/counts" && perception_ != nullptr &&
      (method == "GET" || method == "DELETE")) {
    if (method == "DELETE") perception_->reset_counts();  // a new dive starts from nothing
    respond(json_response(req, http::status::ok, perception_->counts_json().dump()));
    return;
  }
  if (constexpr std::string_view kLatest = "/api/v1/detections/";
      perception_ != nullptr && method == "GET" && path.rfind(kLatest, 0) == 0 &&
      path.find('/', kLatest.size()) == std::string::npos && path.size() > kLatest.size()) {
    perception_->latest_detections(req, path.substr(kLatest.size()), respond);
    return;
  }
  if (perception_ != nullptr && perception_->handle(req, path, respond)) return;
  if (faults_ != nullptr && faults_->handle(req, path, respond)) return;
  if (photosphere_ != nullptr && photosphere_->handle(req, path, respond)) return;

  bool path_known = false;
  bool method_known = false;
  std::string allow, param, pattern;
  for (const auto& r : routes()) {
    std::string p;
    if (route_matches(r.path, path, &p)) {
      path_known = true;
      if (r.method == method) {
        method_known = true;
        param = p;
        pattern = r.path;
      }
      allow += (allow.empty() ? "" : ", ") + r.method;
    }
  }
  if (!path_known) {
    respond(error_response(
        req, http::status::not_found,
        {"not_found", "no such API path: " + path + " (see /api/v1/openapi.json)", ""}));
    return;
  }
  if (!method_known) {
    auto res = error_response(
        req, http::status::method_not_allowed,
        {"method_not_allowed", method + " is not allowed on " + path + "; allowed: " + allow, ""});
    res.set(http::field::allow, allow);
    respond(std::move(res));
    return;
  }
  const std::string route = method + " " + pattern.substr(kPrefix.size());
  if (route.rfind("GET /cameras", 0) == 0) {
    if (video_ == nullptr) {
      respond(json_response(req, http::status::ok, json{{"cameras", json::array()}}.dump()));
    } else {
      video_->handle_rest(req, path, std::move(respond));
    }
    return;
  }

  if (route == "POST /measure") {
    if (video_ == nullptr) {
      respond(error_response(
          req, http::status::not_found,
          {"camera_not_found", "this server has no cameras to measure on", "camera"}));
    } else {
      video_->measure(req, std::move(respond));
    }
    return;
  }

  vehicle::control::ControlSnapshot snap;
  const bool have_snap = gateway_.snapshot(snap);
  auto& lease = gateway_.lease();

  if (route == "GET /state" || route == "GET /telemetry") {
    if (!have_snap) {
      respond(
          error_response(req, http::status::service_unavailable,
                         {"not_ready", "no vehicle state yet; the control loop is starting", ""}));
      return;
    }
    const json body = route == "GET /state" ? proto::state_json(snap, lease.info())
                                            : proto::telemetry_json(snap, snap.cycle, lease.info());
    respond(json_response(req, http::status::ok, body.dump()));
    return;
  }
  if (route == "GET /alerts") {
    json a = json::array();
    for (const auto& x : gateway_.alerts().history()) a.push_back(x);
    respond(json_response(req, http::status::ok,
                          json{{"alerts", a}, {"active", gateway_.alerts().active_json()}}.dump()));
    return;
  }
  if (route == "GET /config") {
    respond(
        json_response(req, http::status::ok, config_json(gateway_.parameters().config()).dump()));
    return;
  }
  if (route == "GET /parameters") {
    respond(json_response(req, http::status::ok, gateway_.parameters().list().dump()));
    return;
  }
  if (route == "GET /thrusters") {
    if (!have_snap) {
      respond(
          error_response(req, http::status::service_unavailable,
                         {"not_ready", "no vehicle state yet; the control loop is starting", ""}));
      return;
    }
    respond(json_response(req, http::status::ok, gateway_.thrusters().describe(snap).dump()));
    return;
  }
  if (route == "GET /manipulators") {
    const json none = {{"arms", json::array()}};
    respond(json_response(req, http::status::ok,
                          (manipulators_ ? manipulators_->state_json() : none).dump()));
    return;
  }
  if (route == "GET /pilot" || route == "GET /pilot/requests/{id}") {
    if (handover_ == nullptr) {
      respond(no_handover(req));
      return;
    }
    if (route == "GET /pilot") {
      respond(json_response(req, http::status::ok, handover_->lease_json().dump()));
      return;
    }
    const auto n = request_id(param);
    const auto j = n ? handover_->request_json(*n) : std::nullopt;
    respond(j ? json_response(req, http::status::ok, j->dump()) : unknown_request(req, param));
    return;
  }
  if (route == "GET /openapi.json") {
    respond(json_response(req, http::status::ok, std::string(proto::openapi_document())));
    return;
  }

  json body;
  proto::FieldError err;
  if (method == "POST" || method == "PUT") {
    if (!parse_body(req, body, err)) {
      respond(error_response(req, http::status::bad_request, err));
      return;
    }
  }
  const auto& clock = gateway_.clock();

  if (route == "POST /allocation/solve") {  // a dry run: the vehicle does not move, no lease
    solve_allocation(req, body, respond);
    return;
  }
  if (route == "POST /pilot") {
    std::string name, token;
    if (!claimant(req, body, respond, name, token)) return;
    if (auto e = lease.acquire_rest(name, clock.now_mono_ns(), clock.now_utc_us(), token)) {
      respond(error_response(req, http::status::conflict, *e));
      return;
    }
    gateway_.pilot_changed();
    const json out = {{"token", token},
                      {"pilot", proto::pilot_json(lease.info())},
                      {"input_timeout_s", gateway_.input_timeout_s()},
                      {"lease_timeout_s", gateway_.parameters().config().auth.lease_timeout_s}};
    respond(json_response(req, http::status::ok, out.dump()));
    return;
  }

  const bool answering =
      route == "POST /pilot/requests/{id}/grant" || route == "POST /pilot/requests/{id}/deny";
  if ((route == "POST /pilot/requests" || answering) && handover_ == nullptr) {
    respond(no_handover(req));
    return;
  }
  if (route == "POST /pilot/requests") {
    request_pilot(req, body, respond);
    return;
  }

  // Everything below commands the vehicle: the lease is needed.
  const std::string token = bearer_token(req);
  if (auto e = lease.check_token(token)) {
    const auto status =
        e->code == "pilot_taken" ? http::status::conflict : http::status::unauthorized;
    respond(error_response(req, status, *e));
    return;
  }

  if (answering) {
    answer_request(req, param, route == "POST /pilot/requests/{id}/grant", respond);
    return;
  }
  if (route == "DELETE /pilot") {
    lease.release_rest(token);
    gateway_.pilot_lost();
    respond(json_response(req, http::status::ok, json{{"released", true}}.dump()));
    return;
  }
  if (route == "POST /manipulators/{arm}") {
    std::optional<proto::FieldError> e;
    if (!body.is_object() || !body.contains("axes")) {
      e = proto::FieldError{"missing_field",
                            "send {\"axes\": {\"gripper\": -1}} (velocities in [-1, 1] by axis "
                            "name, or a list in axis order)",
                            "axes"};
    } else if (manipulators_ == nullptr) {
      e = proto::FieldError{"unknown_arm", "this vehicle has no manipulators", "arm"};
    } else {
      e = manipulators_->command(param, body["axes"]);
    }
    if (e) {
      const bool missing = e->code == "unknown_arm";
      respond(
          error_response(req, missing ? http::status::not_found : http::status::bad_request, *e));
      return;
    }
    lease.input_received(clock.now_mono_ns());
    respond(json_response(req, http::status::ok, manipulators_->state_json().dump()));
    return;
  }
  if (route == "POST /alerts/{id}/ack") {
    std::uint64_t id = 0;
    const auto [end, ec] = std::from_chars(param.data(), param.data() + param.size(), id);
    if (ec != std::errc() || end != param.data() + param.size() || id == 0) {
      respond(error_response(
          req, http::status::bad_request,
          {"bad_type", "the alert id in the path must be a positive integer", "id"}));
      return;
    }
    if (auto e = gateway_.acknowledge_alert(id, lease.info().name)) {
      respond(error_response(
          req, e->code == "unknown_alert" ? http::status::not_found : http::status::conflict, *e));
      return;
    }
    lease.input_received(clock.now_mono_ns());
    respond(json_response(
        req, http::status::ok,
        json{{"acknowledged", id}, {"active", gateway_.alerts().active_json()}}.dump()));
    return;
  }
  if (route == "PUT /thrusters/{index}") {
    put_thruster(req, param, body, std::move(respond));
    return;
  }
  if (route == "PUT /parameters/{name}") {
    put_parameter(req, param, body, std::move(respond));
    return;
  }
  if (route == "POST /input") {
    vehicle::control::PilotInput in;
    proto::FieldReader r(body);
    if (!proto::read_input_fields(r, in)) {
      respond(error_response(req, http::status::bad_request, *r.error()));
      return;
    }
    gateway_.input(in);
    respond(json_response(req, http::status::ok, json{{"accepted", true}, {"seq", in.seq}}.dump()));
    return;
  }

  ControlCommand cmd;
  if (route == "POST /arm") {
    cmd.kind = ControlCommand::Kind::kArm;
  } else if (route == "POST /disarm") {
    cmd.kind = ControlCommand::Kind::kDisarm;
  } else {  // PUT /mode: the only route left
    proto::FieldReader r(body);
    cmd.kind = ControlCommand::Kind::kSetMode;
    if (!proto::read_mode_field(r, cmd.mode)) {
      respond(error_response(req, http::status::bad_request, *r.error()));
      return;
    }
  }
  // The answer comes from the control loop once the command is applied.
  lease.input_received(clock.now_mono_ns());
  gateway_.command(cmd, [this, req, respond = std::move(respond)](const ControlEvent& e) {
    if (!e.ok) {
      respond(refusal_response(req, e));
      return;
    }
    vehicle::control::ControlSnapshot s;
    gateway_.snapshot(s);
    json out = proto::state_json(s, gateway_.lease().info());
    out["armed"] = e.armed;  // the snapshot may be one cycle older than the answer
    out["mode"] = std::string(to_string(e.mode));
    respond(json_response(req, http::status::ok, out.dump()));
  });
}

}  // namespace scorpion::server
