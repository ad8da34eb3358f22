#pragma once

#include <functional>
#include <string>
#include <vector>

#include "server/Net.hpp"
#include "server/ServerConfig.hpp"
#include "vehicle/control/AllocationStage.hpp"

namespace scorpion::server {

class VehicleGateway;
class WsHub;
class PilotHandover;
namespace video {
class VideoService;
}
namespace janus {
class JanusService;
}
namespace webrtc {
class WebRtcService;
}
namespace recording {
class RecordingService;
}
namespace manipulator {
class ManipulatorService;
}
namespace perception {
class PerceptionService;
}
namespace auth {
class AuthService;
}
namespace missionlog {
class MissionLogService;
}
namespace photosphere {
class PhotosphereService;
}
namespace faults {
class FaultService;
}

// The REST API under /api/v1. Reads answer at once from the newest snapshot; commands go to
// the control loop and are answered when it has applied them.
class RestApi {
 public:
  using Respond = std::function<void(Response)>;
  struct Route {
    std::string method;  // upper case, as in OpenAPI (lower-cased there)
    std::string path;    // full path, e.g. /api/v1/state; {name} matches one path segment
  };

  RestApi(VehicleGateway& gateway, WsHub& hub, const ServerConfig& cfg,
          video::VideoService* video = nullptr, webrtc::WebRtcService* webrtc = nullptr,
          recording::RecordingService* recordings = nullptr,
          perception::PerceptionService* perception = nullptr);
  // The arms' routes (GET and POST /api/v1/manipulators...); none without it.
  void set_manipulators(manipulator::ManipulatorService* m) { manipulators_ = m; }
  // The simulator's faults (GET /api/v1/sim/faults, PUT/DELETE .../{name}).
  void set_faults(faults::FaultService* f) { faults_ = f; }
  // The photosphere (POST/DELETE/GET /api/v1/photosphere, GET /api/v1/photospheres...).
  void set_photosphere(photosphere::PhotosphereService* p) { photosphere_ = p; }
  void set_missionlog(missionlog::MissionLogService* m) { missionlog_ = m; }

  // The routes this server really serves (tested against proto/openapi.json).
  static const std::vector<Route>& routes();
  // With auth.required, the lease is taken by a logged-in session under its account's name
  // and its token is the session's (one Bearer token for everything).
  void set_auth(auth::AuthService* a) { auth_ = a; }
  // Requests to pilot (GET /pilot, /pilot/requests...); without it they answer 503.
  void set_handover(PilotHandover* h) { handover_ = h; }
  // The topside Janus (GET /janus); without it the route says it is not configured.
  void set_janus(janus::JanusService* j) { janus_ = j; }
  void handle(const Request& req, Respond respond);

 private:
  void solve_allocation(const Request& req, const nlohmann::json& body, const Respond& respond);
  void put_thruster(const Request& req, const std::string& index, const nlohmann::json& body,
                    Respond respond);
  void put_parameter(const Request& req, const std::string& name, const nlohmann::json& body,
                     Respond respond);
  // Who claims the lease (POST /pilot, /pilot/requests): the body's name, or with auth the
  // login's name and token; false (and the 400 answered) for a bad name.
  bool claimant(const Request& req, const nlohmann::json& body, const Respond& respond,
                std::string& name, std::string& token);
  // POST /pilot/requests: nobody piloting gives the lease at once (200), else 202 pending.
  void request_pilot(const Request& req, const nlohmann::json& body, const Respond& respond);
  // POST /pilot/requests/{id}/grant|deny, by the lease's holder (checked before).
  void answer_request(const Request& req, const std::string& id, bool grant,
                      const Respond& respond);

  VehicleGateway& gateway_;
  WsHub& hub_;
  video::VideoService* video_;  // the cameras' routes; null = no video
  webrtc::WebRtcService* webrtc_;
  recording::RecordingService* recordings_;
  perception::PerceptionService* perception_;  // detection counts; null = none
  auth::AuthService* auth_ = nullptr;
  manipulator::ManipulatorService* manipulators_ = nullptr;
  faults::FaultService* faults_ = nullptr;
  photosphere::PhotosphereService* photosphere_ = nullptr;
  missionlog::MissionLogService* missionlog_ = nullptr;
  PilotHandover* handover_ = nullptr;
  janus::JanusService* janus_ = nullptr;
  // Dry runs get a solver of their own: the control loop's is never touched from here.
  vehicle::control::AllocationStage dry_run_;
};

// Whether path matches a route's template ({x} is one non-empty segment); the segment that
// matched the last {x} goes to *param.
bool route_matches(const std::string& pattern, const std::string& path, std::string* param);

// The token of an "Authorization: Bearer <token>" header; empty without one.
std::string bearer_token(const Request& req);

// A JSON response with the request's HTTP version and keep-alive.
Response json_response(const Request& req, http::status status, const std::string& body);

}  // namespace scorpion::server
