#include "server/missionlog/MissionLogService.hpp"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "server/ServerConfig.hpp"
#include "server/VehicleGateway.hpp"
#include "server/missionlog/TelemetryCsv.hpp"

namespace scorpion::server::missionlog {

namespace fs = std::filesystem;
using nlohmann::json;
using vehicle::control::ControlEvent;

namespace {

constexpr std::string_view kBase = "/api/v1/logs";

Response error_json(const Request& req, http::status status, const proto::FieldError& e) {
  return json_response(req, status, proto::rest_error(e).dump());
}

// "dive-20261222-093052" from a UTC time in microseconds.
std::string dive_name(std::int64_t t_utc_us) {
  const std::time_t t = static_cast<std::time_t>(t_utc_us / 1'000'000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "dive-%Y%m%d-%H%M%S", &tm);
  return buf;
}

// A folder or file name from a URL that stays inside the logs folder.
bool plain_name(const std::string& s) {
  return !s.empty() && s.find('/') == std::string::npos && s.find('\\') == std::string::npos &&
         s.front() != '.';
}

}  // namespace

MissionLogService::MissionLogService(net::io_context& ioc, VehicleGateway& gateway,
                                     const ServerConfig& cfg)
    : ioc_(ioc),
      gateway_(gateway),
      dir_(cfg.mission_log_dir),
      start_(cfg.mission_log_start),
      period_ns_(static_cast<std::int64_t>(1e9 / cfg.mission_log_telemetry_hz)),
      end_after_ns_(static_cast<std::int64_t>(cfg.mission_log_end_after_disarm_s * 1e9)),
      rotate_bytes_(static_cast<std::uint64_t>(cfg.mission_log_rotate_mb * 1024 * 1024)),
      timer_(ioc) {
  events_.header = EventCsv::header();
}

MissionLogService::~MissionLogService() {
  stop();
}

void MissionLogService::start() {
  if (start_ == "off") return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    throw std::runtime_error("mission_log.dir '" + dir_ + "' cannot be created: " + ec.message() +
                             "; choose a writable folder");
  }
  const auto clock_now = [this] {
    return std::pair{gateway_.clock().now_utc_us(), gateway_.clock().now_mono_ns()};
  };
  std::weak_ptr<bool> alive = alive_;
  gateway_.on_event([this, alive](const ControlEvent& e, std::uint64_t) {
    if (alive.expired() || e.kind != ControlEvent::Kind::kStateChanged) return;
    if (dive_.empty() && e.armed) open_dive(e.t_utc_us);
    if (dive_.empty()) return;
    EventCsv::Event ev;
    ev.t_utc_us = e.t_utc_us;
    ev.t_mono_ns = e.t_mono_ns;
    ev.kind = "state";
    ev.code = std::string(vehicle::control::to_string(e.mode));
    ev.detail = e.armed ? "armed" : "disarmed";
    if (e.armed) disarmed_since_ns_ = 0;
    event(std::move(ev));
  });
  gateway_.on_command([this, alive, clock_now](const std::string& words, const ControlEvent& e) {
    if (alive.expired()) return;
    if (dive_.empty() && e.ok && words == "arm") open_dive(gateway_.clock().now_utc_us());
    if (dive_.empty()) return;
    EventCsv::Event ev;
    std::tie(ev.t_utc_us, ev.t_mono_ns) = clock_now();
    ev.kind = "command";
    ev.code = words;
    ev.detail = e.ok ? "ok" : "refused " + std::string(e.code_str());
    ev.who = lease_holder();
    ev.message = std::string(e.message_str());
    event(std::move(ev));
  });
  gateway_.on_alert([this, alive, clock_now](const json& m) {
    if (alive.expired() || dive_.empty()) return;
    EventCsv::Event ev;
    std::tie(ev.t_utc_us, ev.t_mono_ns) = clock_now();
    const bool ack = m.value("type", "") == "alert_ack";
    ev.kind = ack ? "alert_ack" : "alert";
    ev.code = m.value("code", "");
    ev.severity = m.value("severity", "");
    if (ack) {
      ev.detail = "id " + std::to_string(m.value("alert_id", 0));
      ev.who = m.value("by", "");
    } else {
      ev.detail = m.value("active", true) ? "active" : "cleared";
    }
    ev.message = m.value("message", "");
    event(std::move(ev));
  });
  gateway_.on_pilot([this, alive, clock_now] {
    if (alive.expired()) return;
    const std::string now = lease_holder();
    const bool changed = !last_pilot_ || *last_pilot_ != now;
    last_pilot_ = now;
    if (dive_.empty() || !changed) return;
    EventCsv::Event ev;
    std::tie(ev.t_utc_us, ev.t_mono_ns) = clock_now();
    ev.kind = "pilot";
    ev.who = now;
    ev.detail = now.empty() ? "released" : "took the lease via " + gateway_.lease().info().via;
    event(std::move(ev));
  });
  if (start_ == "always") open_dive(gateway_.clock().now_utc_us());
  tick();
}

void MissionLogService::stop() {
  if (stopped_) return;
  stopped_ = true;
  alive_.reset();
  timer_.cancel();
  if (!dive_.empty()) close_dive("the server stopped");
}

std::string MissionLogService::lease_holder() const {
  const auto p = gateway_.lease().info();
  return p.held ? p.name : "";
}

void MissionLogService::tick() {
  vehicle::control::ControlSnapshot s;
  if (gateway_.snapshot(s)) {
    const std::int64_t now = gateway_.clock().now_mono_ns();
    if (dive_.empty() && s.armed) open_dive(s.state.t_utc_us);
    if (!dive_.empty()) {
      std::string row;
      TelemetryCsv::append_row(row, s, thrusters_);
      write(telemetry_, std::move(row), 1);
      if (s.armed) {
        was_armed_ = true;
        disarmed_since_ns_ = 0;
      } else if (was_armed_) {
        if (disarmed_since_ns_ == 0) disarmed_since_ns_ = now;
        if (now - disarmed_since_ns_ >= end_after_ns_) close_dive("disarmed");
      }
    }
  }
  timer_.expires_after(std::chrono::nanoseconds(period_ns_));
  std::weak_ptr<bool> alive = alive_;
  timer_.async_wait([this, alive](error_code ec) {
    if (!ec && !alive.expired()) tick();
  });
}

void MissionLogService::open_dive(std::int64_t t_utc_us) {
  std::string name = dive_name(t_utc_us);
  std::error_code ec;
  for (int k = 2; fs::exists(fs::path(dir_) / name, ec); ++k) {
    name = dive_name(t_utc_us) + "-" + std::to_string(k);
  }
  fs::create_directories(fs::path(dir_) / name, ec);
  if (ec) {
    problem("mission_log_failed", "the mission log cannot create '" +
                                      (fs::path(dir_) / name).string() + "': " + ec.message() +
                                      "; check mission_log.dir's disk");
    return;
  }
  vehicle::control::ControlSnapshot s;
  thrusters_ = gateway_.snapshot(s) ? s.thruster_count : 0;
  dive_ = name;
  was_armed_ = false;
  disarmed_since_ns_ = 0;
  telemetry_.header = TelemetryCsv::header(thrusters_);
  for (File* f : {&telemetry_, &events_}) {
    f->part = 0;
    open_file(*f);
  }
  std::clog << "scorpiond: mission log " << (fs::path(dir_) / name).string() << "\n";
  EventCsv::Event ev;
  ev.t_utc_us = gateway_.clock().now_utc_us();
  ev.t_mono_ns = gateway_.clock().now_mono_ns();
  ev.kind = "log";
  ev.code = "opened";
  ev.who = lease_holder();
  ev.message = "dive " + name;
  event(std::move(ev));
}

void MissionLogService::close_dive(const std::string& why) {
  EventCsv::Event ev;
  ev.t_utc_us = gateway_.clock().now_utc_us();
  ev.t_mono_ns = gateway_.clock().now_mono_ns();
  ev.kind = "log";
  ev.code = "closed";
  ev.message = why;
  event(std::move(ev));
  for (File* f : {&telemetry_, &events_}) f->writer.reset();  // written, synced, closed
  std::clog << "scorpiond: mission log " << dive_ << " closed (" << why << ")\n";
  dive_.clear();
}

void MissionLogService::open_file(File& f) {
  f.writer.reset();
  f.bytes = 0;
  const std::string file =
      f.part == 0 ? f.stem + ".csv" : f.stem + "." + std::to_string(f.part) + ".csv";
  recording::RowFileWriter::Options o;
  o.path = (fs::path(dir_) / dive_ / file).string();
  o.header = f.header;
  o.what = "the mission log";
  o.code = "mission_log";
  o.disk = "mission_log.dir's disk";
  std::weak_ptr<bool> alive = alive_;
  try {
    f.writer = std::make_unique<recording::RowFileWriter>(
        o, gateway_.clock(), [this, alive](const std::string& code, const std::string& msg) {
          // From the writer's thread: the alert is raised on the network thread.
          net::post(ioc_, [this, alive, code, msg] {
            if (!alive.expired()) problem(code, msg);
          });
        });
  } catch (const std::exception& e) {
    problem("mission_log_failed", e.what());
  }
}

void MissionLogService::write(File& f, std::string text, std::size_t rows) {
  if (!f.writer) return;
  f.bytes += text.size();
  f.writer->push(std::move(text), rows);
  if (f.bytes >= rotate_bytes_) {
    ++f.part;
    open_file(f);
  }
}

void MissionLogService::event(EventCsv::Event e) {
  std::string row;
  EventCsv::append_row(row, e);
  write(events_, std::move(row), 1);
}

void MissionLogService::problem(const std::string& code, const std::string& message) {
  std::cerr << "scorpiond: " << message << std::endl;
  gateway_.raise_alert(vehicle::safety::AlertSeverity::kWarning, code, message);
}

bool MissionLogService::handle(const Request& req, const std::string& path,
                               const RestApi::Respond& respond) {
  if (path != kBase && path.rfind(std::string(kBase) + "/", 0) != 0) return false;
  const std::string method(req.method_string());
  const auto not_allowed = [&](const char* allowed) {
    auto r = error_json(
        req, http::status::method_not_allowed,
        {"method_not_allowed", method + " is not allowed on " + path + "; use " + allowed, ""});
    r.set(http::field::allow, allowed);
    respond(std::move(r));
  };
  if (path == kBase) {
    if (method != "GET") {
      not_allowed("GET");
      return true;
    }
    list(req, respond);
    return true;
  }
  const std::string rest = path.substr(kBase.size() + 1);
  const auto slash = rest.find('/');
  const std::string dive = rest.substr(0, slash);
  if (slash == std::string::npos) {
    if (method != "DELETE") {
      not_allowed("DELETE");
      return true;
    }
    remove(req, dive, respond);
    return true;
  }
  if (method != "GET") {
    not_allowed("GET");
    return true;
  }
  serve_file(req, dive, rest.substr(slash + 1), respond);
  return true;
}

void MissionLogService::list(const Request& req, const RestApi::Respond& respond) const {
  json logs = json::array();
  std::error_code ec;
  std::vector<fs::path> dives;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    if (e.is_directory(ec)) dives.push_back(e.path());
  }
  std::sort(dives.begin(), dives.end(), std::greater<>());  // newest first: names are times
  for (const auto& d : dives) {
    json files = json::array();
    std::uintmax_t total = 0;
    std::vector<fs::path> names;
    for (const auto& f : fs::directory_iterator(d, ec)) {
      if (f.is_regular_file(ec)) names.push_back(f.path());
    }
    std::sort(names.begin(), names.end());
    for (const auto& f : names) {
      const auto bytes = fs::file_size(f, ec);
      total += ec ? 0 : bytes;
      files.push_back({{"name", f.filename().string()},
                       {"bytes", ec ? 0 : bytes},
                       {"url", std::string(kBase) + "/" + d.filename().string() + "/" +
                                   f.filename().string()}});
    }
    const std::string name = d.filename().string();
    logs.push_back({{"name", name}, {"active", name == dive_}, {"bytes", total}, {"files", files}});
  }
  json body = {{"dir", dir_},
               {"active", dive_.empty() ? json() : json(dive_)},
               {"start", start_},
               {"logs", logs}};
  respond(json_response(req, http::status::ok, body.dump()));
}

void MissionLogService::serve_file(const Request& req, const std::string& dive,
                                   const std::string& file, const RestApi::Respond& respond) const {
  const fs::path p = fs::path(dir_) / dive / file;
  std::error_code ec;
  if (!plain_name(dive) || !plain_name(file) || !fs::is_regular_file(p, ec)) {
    respond(error_json(
        req, http::status::not_found,
        {"not_found", "no log file '" + dive + "/" + file + "'; GET /api/v1/logs lists them",
         "file"}));
    return;
  }
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Response res{http::status::ok, req.version()};
  res.set(http::field::server, "scorpiond");
  res.set(http::field::content_type, "text/csv; charset=utf-8");
  res.set(http::field::content_disposition, "attachment; filename=\"" + dive + "-" + file + "\"");
  res.keep_alive(req.keep_alive());
  res.body() = std::move(bytes);
  res.prepare_payload();
  respond(std::move(res));
}

void MissionLogService::remove(const Request& req, const std::string& dive,
                               const RestApi::Respond& respond) {
  const fs::path p = fs::path(dir_) / dive;
  std::error_code ec;
  if (!plain_name(dive) || !fs::is_directory(p, ec)) {
    respond(error_json(
        req, http::status::not_found,
        {"not_found", "no mission log '" + dive + "'; GET /api/v1/logs lists them", "dive"}));
    return;
  }
  if (dive == dive_) {
    respond(error_json(req, http::status::conflict,
                       {"log_active",
                        "the mission log '" + dive +
                            "' is being written (the vehicle is armed or disarmed for less "
                            "than mission_log.end_after_disarm_s): delete it once it is closed",
                        "dive"}));
    return;
  }
  fs::remove_all(p, ec);
  if (ec) {
    respond(error_json(
        req, http::status::internal_server_error,
        {"delete_failed", "the mission log '" + dive + "' could not be deleted: " + ec.message(),
         "dive"}));
    return;
  }
  std::clog << "scorpiond: mission log " << dive << " deleted\n";
  respond(json_response(req, http::status::ok, json{{"deleted", dive}}.dump()));
}

}  // namespace scorpion::server::missionlog
