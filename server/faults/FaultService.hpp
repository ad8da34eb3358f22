#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "proto/FieldReader.hpp"
#include "server/Net.hpp"
#include "server/RestApi.hpp"
#include "server/ServerConfig.hpp"
#include "vehicle/sim/faults/FaultKind.hpp"

namespace scorpion::server {
class VehicleGateway;
class WsHub;
namespace video {
class VideoService;
}
}  // namespace scorpion::server

namespace scorpion::server::faults {

// Faults on demand while the simulator runs (the instructor's tools): the vehicle's faults go to
// the simulator through the control loop's queue; a camera's act on its synthetic renderer
// (VideoService); the tether's on the consoles' sockets (WsHub). REST
// (GET /api/v1/sim/faults, PUT and DELETE /api/v1/sim/faults/{name}) and /ws (set_fault,
// clear_fault) both come here; on a real backend every injection is refused with a reason.
// Network thread only.
class FaultService {
 public:
  using Done = std::function<void(const std::optional<proto::FieldError>&)>;

  FaultService(net::io_context& ioc, VehicleGateway& gateway, WsHub& hub,
               video::VideoService& video, const ServerConfig& cfg);

  // True when the path is one of this service's (the answer has been or will be sent).
  bool handle(const Request& req, const std::string& path, const RestApi::Respond& respond);
  // body: {"params": {name: number}} with the catalogue's parameter names (missing ones take
  // their defaults), and "camera" for a camera fault.
  void set(const std::string& name, const nlohmann::json& body, Done done);
  void clear(const std::string& name, Done done);
  // The catalogue, what is in force, and whether faults can be injected here.
  [[nodiscard]] nlohmann::json status_json() const;

 private:
  struct ServerFault {  // a camera's or the tether's, kept here
    std::array<double, 2> params{};
    std::string camera;
    std::int64_t since_utc_us = 0;
  };
  std::optional<proto::FieldError> parse(vehicle::sim::faults::FaultKind kind,
                                         const nlohmann::json& body, std::array<double, 2>& params,
                                         std::string& camera) const;
  std::optional<proto::FieldError> apply_server_fault(vehicle::sim::faults::FaultKind kind, bool on,
                                                      const std::array<double, 2>& params,
                                                      const std::string& camera);
  void vehicle_command(bool set, vehicle::sim::faults::FaultKind kind,
                       const std::array<double, 2>& params, Done done);
  void end_tether_drop(std::uint64_t generation);

  net::io_context& ioc_;
  VehicleGateway& gateway_;
  WsHub& hub_;
  video::VideoService& video_;
  bool simulator_;
  std::map<vehicle::sim::faults::FaultKind, ServerFault> server_faults_;
  net::steady_timer tether_timer_;
  std::uint64_t tether_generation_ = 0;
};

}  // namespace scorpion::server::faults
