#include "server/faults/FaultService.hpp"

#include <chrono>
#include <cmath>

#include "proto/ServerMessages.hpp"
#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"
#include "server/video/VideoService.hpp"
#include "vehicle/sim/faults/FaultSet.hpp"

namespace scorpion::server::faults {

using nlohmann::json;
using vehicle::sim::faults::FaultKind;
using vehicle::sim::faults::FaultScope;
namespace sf = vehicle::sim::faults;

namespace {

constexpr std::string_view kPrefix = "/api/v1/sim/faults";

Response error(const Request& req, http::status st, const proto::FieldError& e) {
  return json_response(req, st, proto::rest_error(e).dump());
}

http::status status_for(const proto::FieldError& e) {
  if (e.code == "unknown_fault" || e.code == "unknown_camera") return http::status::not_found;
  if (e.code == "faults_unsupported") return http::status::conflict;
  if (e.code == "timeout" || e.code == "busy") return http::status::service_unavailable;
  return http::status::bad_request;
}

proto::FieldError unknown(const std::string& name) {
  return {"unknown_fault",
          "no fault '" + name + "'; the simulator has: " + std::string(sf::fault_names()), "fault"};
}

}  // namespace

FaultService::FaultService(net::io_context& ioc, VehicleGateway& gateway, WsHub& hub,
                           video::VideoService& video, const ServerConfig& cfg)
    : ioc_(ioc),
      gateway_(gateway),
      hub_(hub),
      video_(video),
      simulator_(cfg.backend == vehicle::backend::BackendKind::kSim),
      tether_timer_(ioc) {}

json FaultService::status_json() const {
  vehicle::control::ControlSnapshot snap;
  const bool have = gateway_.snapshot(snap);
  json list = json::array();
  for (const auto& f : sf::fault_catalogue()) {
    json params = json::array();
    for (const auto& p : f.params) {
      if (p.name.empty()) continue;
      params.push_back({{"name", p.name},
                        {"unit", p.unit},
                        {"min", p.min},
                        {"max", p.max},
                        {"default", p.default_value},
                        {"integer", p.integer}});
    }
    json item = {{"name", f.name},
                 {"scope", sf::to_string(f.scope)},
                 {"description", f.description},
                 {"params", params},
                 {"active", false}};
    json values = json::object();
    if (f.scope == FaultScope::kVehicle) {
      const auto& e = snap.faults.get(f.kind);
      if (have && e.active) {
        item["active"] = true;
        for (std::size_t i = 0; i < f.params.size(); ++i) {
          if (!f.params[i].name.empty()) values[std::string(f.params[i].name)] = e.params[i];
        }
        item["since_mono_ns"] = e.since_mono_ns;
      }
    } else if (const auto it = server_faults_.find(f.kind); it != server_faults_.end()) {
      item["active"] = true;
      for (std::size_t i = 0; i < f.params.size(); ++i) {
        if (!f.params[i].name.empty()) values[std::string(f.params[i].name)] = it->second.params[i];
      }
      if (!it->second.camera.empty()) item["camera"] = it->second.camera;
      item["since_utc_us"] = it->second.since_utc_us;
    }
    if (item["active"].get<bool>()) item["values"] = values;
    list.push_back(std::move(item));
  }
  json out = {{"available", simulator_}, {"faults", list}};
  if (!simulator_) {
    out["reason"] = "faults are injected only into the simulator (server.backend sim)";
  }
  return out;
}

std::optional<proto::FieldError> FaultService::parse(FaultKind kind, const json& body,
                                                     std::array<double, 2>& params,
                                                     std::string& camera) const {
  const auto& info = sf::fault_info(kind);
  params = sf::default_params(kind);
  if (!body.is_null() && !body.is_object()) {
    return proto::FieldError{"bad_type", "the body must be a JSON object: {\"params\": {...}}", ""};
  }
  if (body.is_object()) {
    for (const auto& [key, v] : body.items()) {
      if (key != "params" && key != "camera" && key != "type" && key != "id" && key != "fault") {
        return proto::FieldError{"unknown_field",
                                 "field '" + key +
                                     "' is not known here: send \"params\" (and "
                                     "\"camera\" for a camera fault)",
                                 key};
      }
    }
    if (body.contains("params")) {
      const json& p = body["params"];
      if (!p.is_object()) {
        return proto::FieldError{"bad_type", "field 'params' must be an object of numbers",
                                 "params"};
      }
      for (const auto& [key, v] : p.items()) {
        std::size_t slot = info.params.size();
        for (std::size_t i = 0; i < info.params.size(); ++i) {
          if (!info.params[i].name.empty() && info.params[i].name == key) slot = i;
        }
        const std::string field = "params." + key;
        if (slot == info.params.size()) {
          std::string names;
          for (const auto& ip : info.params) {
            if (!ip.name.empty()) names += (names.empty() ? "" : ", ") + std::string(ip.name);
          }
          return proto::FieldError{
              "unknown_field",
              "fault '" + std::string(info.name) + "' has no parameter '" + key + "'" +
                  (names.empty() ? std::string(" (it takes none)") : "; it takes " + names),
              field};
        }
        if (!v.is_number() || !std::isfinite(v.get<double>())) {
          return proto::FieldError{"bad_type", "field '" + field + "' must be a finite number",
                                   field};
        }
        params[slot] = v.get<double>();
      }
    }
  }
  if (std::string why = sf::check_params(kind, params); !why.empty()) {
    return proto::FieldError{"out_of_range", why, "params"};
  }
  if (info.scope == FaultScope::kCamera) {
    if (!body.is_object() || !body.contains("camera") || !body["camera"].is_string()) {
      return proto::FieldError{"missing_field",
                               "a camera fault needs \"camera\": the camera's id (GET "
                               "/api/v1/cameras)",
                               "camera"};
    }
    camera = body["camera"].get<std::string>();
    if (!video_.has_camera(camera)) {
      return proto::FieldError{"unknown_camera",
                               "no camera '" + camera + "' (GET /api/v1/cameras lists them)",
                               "camera"};
    }
  }
  return std::nullopt;
}

void FaultService::set(const std::string& name, const json& body, Done done) {
  const auto kind = sf::fault_from_string(name);
  if (!kind) {
    done(unknown(name));
    return;
  }
  if (!simulator_) {
    done(proto::FieldError{"faults_unsupported",
                           "faults are injected only into the simulator (server.backend sim); "
                           "this scorpiond drives a real vehicle",
                           "fault"});
    return;
  }
  std::array<double, 2> params{};
  std::string camera;
  if (auto err = parse(*kind, body, params, camera)) {
    done(err);
    return;
  }
  if (sf::fault_info(*kind).scope == FaultScope::kVehicle) {
    vehicle_command(true, *kind, params, std::move(done));
    return;
  }
  done(apply_server_fault(*kind, true, params, camera));
}

void FaultService::clear(const std::string& name, Done done) {
  const auto kind = sf::fault_from_string(name);
  if (!kind) {
    done(unknown(name));
    return;
  }
  if (!simulator_) {
    done(proto::FieldError{"faults_unsupported",
                           "faults are injected only into the simulator (server.backend sim)",
                           "fault"});
    return;
  }
  if (sf::fault_info(*kind).scope == FaultScope::kVehicle) {
    vehicle_command(false, *kind, {}, std::move(done));
    return;
  }
  const auto it = server_faults_.find(*kind);
  const std::string camera = it != server_faults_.end() ? it->second.camera : std::string();
  done(apply_server_fault(*kind, false, {}, camera));
}

void FaultService::vehicle_command(bool set, FaultKind kind, const std::array<double, 2>& params,
                                   Done done) {
  vehicle::control::ControlCommand c;
  c.kind = set ? vehicle::control::ControlCommand::Kind::kSetFault
               : vehicle::control::ControlCommand::Kind::kClearFault;
  c.fault = kind;
  c.fault_params = params;
  gateway_.command(c, [done = std::move(done)](const vehicle::control::ControlEvent& e) {
    if (e.ok) {
      done(std::nullopt);
    } else {
      done(proto::FieldError{std::string(e.code_str()), std::string(e.message_str()), "params"});
    }
  });
}

std::optional<proto::FieldError> FaultService::apply_server_fault(
    FaultKind kind, bool on, const std::array<double, 2>& params, const std::string& camera) {
  const std::string what(sf::to_string(kind));
  if (sf::fault_info(kind).scope == FaultScope::kCamera) {
    if (!camera.empty()) {
      const bool lost = kind == FaultKind::kCameraLost;
      if (!video_.set_camera_fault(camera, lost, on)) {
        return proto::FieldError{"faults_unsupported",
                                 "camera '" + camera +
                                     "' is not a simulated camera: only the "
                                     "simulator's cameras take faults",
                                 "camera"};
      }
    }
  } else if (kind == FaultKind::kTetherDrop) {
    hub_.set_tether_down(on, on ? "the tether's data link dropped (a simulated fault)" : "");
    tether_timer_.cancel();
    const std::uint64_t generation = ++tether_generation_;
    if (on) {
      tether_timer_.expires_after(std::chrono::milliseconds(std::llround(params[0] * 1000)));
      tether_timer_.async_wait([this, generation](error_code ec) {
        if (!ec) end_tether_drop(generation);
      });
    }
  } else if (kind == FaultKind::kTetherDelay) {
    hub_.set_delay(std::chrono::milliseconds(on ? std::llround(params[0]) : 0));
  }
  if (on) {
    server_faults_[kind] = ServerFault{params, camera, gateway_.clock().now_utc_us()};
  } else {
    server_faults_.erase(kind);
  }
  gateway_.raise_alert(vehicle::safety::AlertSeverity::kInfo,
                       on ? "fault_injected" : "fault_cleared",
                       (on ? "instructor injected '" : "instructor cleared '") + what + "'" +
                           (camera.empty() ? std::string() : " on camera '" + camera + "'"));
  return std::nullopt;
}

void FaultService::end_tether_drop(std::uint64_t generation) {
  if (generation != tether_generation_) return;
  server_faults_.erase(FaultKind::kTetherDrop);
  hub_.set_tether_down(false, "");
  gateway_.raise_alert(vehicle::safety::AlertSeverity::kInfo, "fault_cleared",
                       "the simulated tether drop is over: consoles may reconnect");
}

bool FaultService::handle(const Request& req, const std::string& path,
                          const RestApi::Respond& respond) {
  if (path.rfind(kPrefix, 0) != 0) return false;
  const std::string rest = path.substr(kPrefix.size());
  const std::string method(req.method_string());
  if (rest.empty() || rest == "/") {
    if (method != "GET") {
      Response r = error(req, http::status::method_not_allowed,
                         {"method_not_allowed", method + " is not allowed here; use GET", ""});
      r.set(http::field::allow, "GET");
      respond(std::move(r));
      return true;
    }
    respond(json_response(req, http::status::ok, status_json().dump()));
    return true;
  }
  if (rest[0] != '/' || rest.find('/', 1) != std::string::npos) return false;
  const std::string name = rest.substr(1);
  auto answer = [this, req, respond](const std::optional<proto::FieldError>& err) {
    if (err) {
      respond(error(req, status_for(*err), *err));
    } else {
      respond(json_response(req, http::status::ok, status_json().dump()));
    }
  };
  if (method == "PUT") {
    json body = nullptr;
    if (!req.body().empty()) {
      body = json::parse(req.body(), nullptr, false);
      if (body.is_discarded()) {
        answer(proto::FieldError{"bad_json", "the body is not valid JSON", ""});
        return true;
      }
    }
    set(name, body, answer);
    return true;
  }
  if (method == "DELETE") {
    clear(name, answer);
    return true;
  }
  Response r =
      error(req, http::status::method_not_allowed,
            {"method_not_allowed", method + " is not allowed here; use PUT or DELETE", ""});
  r.set(http::field::allow, "PUT, DELETE");
  respond(std::move(r));
  return true;
}

}  // namespace scorpion::server::faults
