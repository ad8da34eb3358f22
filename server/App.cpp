#include "server/App.hpp"

#include <boost/asio/signal_set.hpp>
#include <iostream>

#include "server/Server.hpp"
#include "server/mavlink/LinkFactory.hpp"
#include "server/perception/PerceptionConfig.hpp"
#include "vehicle/core/SteadyClock.hpp"
#include "vehicle/perception/dnn/ShippedModel.hpp"
#include "vehicle/rig/VehicleRig.hpp"
#include "vehicle/sim/camera/BuiltInRenderer.hpp"

namespace scorpion::server {

namespace {

// The vehicle's sections of the configuration, whole: each is checked by its own validate
// when the rig is built.
vehicle::rig::RigConfig rig_config(const ServerConfig& cfg) {
  vehicle::rig::RigConfig r;
  r.backend = cfg.backend;
  r.sim = cfg.sim;
  r.thrusters = cfg.thrusters;
  r.allocation = cfg.allocation;
  r.control = cfg.control;
  auto& a = r.ardusub;
  a.url = cfg.mavlink_url;
  a.station.sysid = static_cast<std::uint8_t>(cfg.mavlink_sysid);
  a.station.compid = static_cast<std::uint8_t>(cfg.mavlink_compid);
  a.station.manual_control_hz = cfg.mavlink_manual_control_hz;
  a.station.link_timeout_s = cfg.mavlink_link_timeout_s;
  a.station.fluid_density_kg_m3 = cfg.water_density_kg_m3;
  a.make_link = mavlink::make_link;
  return r;
}

}  // namespace

struct App::Parts {
  explicit Parts(const ServerConfig& cfg)
      : rig(rig_config(cfg), std::make_unique<vehicle::core::SteadyClock>()),
        server(ioc, cfg, rig.loop(), rig.clock()) {}

  vehicle::rig::VehicleRig rig;
  // Before the server: its sockets and timers must go before the io_context they belong to.
  // Server::shutdown() and the drain in run() leave no handler queued, so destroying the
  // io_context destroys nothing that refers to the server.
  net::io_context ioc{1};
  Server server;
};

App::App(const ServerConfig& cfg) : cfg_(cfg) {
  parts_ = std::make_unique<Parts>(cfg_);
}

App::~App() = default;

int App::run() {
  auto& p = *parts_;
  // Before anything starts: a known size for a class no detector names is a typo to fix.
  if (cfg_.known_sizes_m) {
    perception::check_known_sizes(*cfg_.known_sizes_m, cfg_.cameras, cfg_.perception,
                                  vehicle::perception::dnn::ShippedModel::default_dir());
  }
  const auto sizes = perception::known_sizes_or_default(cfg_.known_sizes_m);
  p.rig.configure();
  p.server.start();
  p.rig.loop().start();
  // Cameras after the loop: each runs on threads of its own and never holds up the loop.
  p.server.video().start(cfg_.cameras,
                         vehicle::sim::camera::built_in_renderer(cfg_.sim.seabed_depth_m),
                         [&p](vehicle::sim::TruthPose& pose) {
                           // A backend without a simulator has no true pose: the synthetic cameras
                           // hold still.
                           const auto* sim = p.rig.sim();
                           return sim != nullptr && sim->truth_pose().read(pose);
                         });
  // Detectors on every camera that has them, each on a worker of its own.
  p.server.perception().start(cfg_.cameras, cfg_.perception, sizes);
  // The topside Janus, when configured: RTP off the cameras' encoders, its API on a thread.
  p.server.janus().start();

  net::signal_set signals(p.ioc, SIGINT, SIGTERM);
  signals.async_wait([&](const error_code& ec, int sig) {
    if (ec) return;
    // Thrusters first: the loop stops and its last write is neutral, whatever the sticks say.
    p.rig.loop().stop();
    p.rig.backend().deactivate();
    std::cout << "scorpiond: signal " << sig << ": thrusters neutral, backend deactivated; exiting"
              << std::endl;
    p.server.shutdown();
    p.ioc.stop();
  });

  const std::string host = cfg_.listen == "0.0.0.0" ? "127.0.0.1" : cfg_.listen;
  std::cout << "scorpiond: " << p.rig.backend().name() << " backend, control loop at "
            << cfg_.control.rate_hz << " Hz\n"
            << "scorpiond: console at http://" << host << ":" << p.server.port() << "/"
            << std::endl;
  p.ioc.run();
  // Drain: the handlers of the connections shutdown() closed run now (with operation_aborted)
  // and release their sessions, so nothing is left queued when the io_context goes; it returns
  // as soon as no work is left.
  p.ioc.restart();
  p.ioc.run_for(std::chrono::seconds(2));
  if (!p.ioc.stopped()) {
    std::cerr << "scorpiond: some connections did not close within 2 s of the shutdown; "
                 "leaving anyway"
              << std::endl;
  }
  p.rig.loop().stop();
  p.rig.backend().shutdown();
  return 0;
}

}  // namespace scorpion::server
