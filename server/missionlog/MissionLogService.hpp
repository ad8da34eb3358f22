#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "server/Net.hpp"
#include "server/RestApi.hpp"
#include "server/missionlog/EventCsv.hpp"
#include "server/recording/RowFileWriter.hpp"

namespace scorpion::server {
class VehicleGateway;
struct ServerConfig;
}  // namespace scorpion::server

namespace scorpion::server::missionlog {

// The mission log: one folder per dive under mission_log.dir, holding telemetry.csv (the loop's
// snapshot at mission_log.telemetry_hz) and events.csv (commands and who held the lease, arming
// and modes, alerts, acknowledgements, pilots), each on its own writer thread, fsynced every
// second, so a dive killed with -9 is whole up to the last second. A dive opens on arming (or
// at start-up with start "always") and closes end_after_disarm_s after a disarm; a file past
// rotate_mb goes on in telemetry.1.csv, ... A disk that refuses rows raises an alert and the
// server goes on. REST: GET /api/v1/logs, GET /api/v1/logs/{dive}/{file},
// DELETE /api/v1/logs/{dive}. Network thread, but for the writers.
class MissionLogService {
 public:
  MissionLogService(net::io_context& ioc, VehicleGateway& gateway, const ServerConfig& cfg);
  ~MissionLogService();
  MissionLogService(const MissionLogService&) = delete;
  MissionLogService& operator=(const MissionLogService&) = delete;

  void start();
  void stop();  // closes the dive in progress (written and synced)

  // The /api/v1/logs routes; false when path is not one of them.
  bool handle(const Request& req, const std::string& path, const RestApi::Respond& respond);

  // The dive being logged ("" when none), for tests and the console.
  [[nodiscard]] const std::string& active_dive() const { return dive_; }

 private:
  struct File {
    std::string stem;  // "telemetry"
    std::string header;
    int part = 0;  // telemetry.csv, then telemetry.1.csv, ...
    std::unique_ptr<recording::RowFileWriter> writer;
    std::uint64_t bytes = 0;  // queued into this part
  };

  void tick();
  void open_dive(std::int64_t t_utc_us);
  void close_dive(const std::string& why);
  void open_file(File& f);
  void write(File& f, std::string text, std::size_t rows);
  void event(EventCsv::Event e);
  void problem(const std::string& code, const std::string& message);
  [[nodiscard]] std::string lease_holder() const;

  void list(const Request& req, const RestApi::Respond& respond) const;
  void serve_file(const Request& req, const std::string& dive, const std::string& file,
                  const RestApi::Respond& respond) const;
  void remove(const Request& req, const std::string& dive, const RestApi::Respond& respond);

  net::io_context& ioc_;
  VehicleGateway& gateway_;
  std::string dir_;
  std::string start_;  // arm, always, off
  std::int64_t period_ns_;
  std::int64_t end_after_ns_;
  std::uint64_t rotate_bytes_;
  net::steady_timer timer_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
  bool stopped_ = false;

  std::string dive_;  // the folder's name while a dive is logged
  int thrusters_ = 0;
  File telemetry_{"telemetry", "", 0, nullptr, 0};
  File events_{"events", "", 0, nullptr, 0};
  bool was_armed_ = false;
  std::int64_t disarmed_since_ns_ = 0;
  std::optional<std::string> last_pilot_;
};

}  // namespace scorpion::server::missionlog
