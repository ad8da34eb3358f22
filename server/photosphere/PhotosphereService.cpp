#include "server/photosphere/PhotosphereService.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"
#include "vehicle/control/ControlCommand.hpp"
#include "vehicle/media/FrameBranch.hpp"
#include "vehicle/media/capture/SampleImage.hpp"
#include "vehicle/sim/render/CameraMount.hpp"

namespace scorpion::server::photosphere {

using nlohmann::json;
using vehicle::control::ControlCommand;
using vehicle::control::ControlEvent;

namespace {

constexpr std::string_view kSweep = "/api/v1/photosphere";
constexpr std::string_view kList = "/api/v1/photospheres";
constexpr double kDeg = M_PI / 180.0;

const char* phase_name(std::uint8_t p) {
  static constexpr const char* kNames[] = {"idle", "starting", "sweeping", "stitching",
                                           "done", "failed",   "aborted"};
  return p < std::size(kNames) ? kNames[p] : "idle";
}

Response error_json(const Request& req, http::status status, const proto::FieldError& e) {
  return json_response(req, status, proto::rest_error(e).dump());
}

// A number field of the request within [lo, hi], or its default when absent.
std::optional<proto::FieldError> read_number(const json& body, const char* field, double lo,
                                             double hi, const char* unit, double& out) {
  if (!body.contains(field)) return std::nullopt;
  const auto& v = body[field];
  if (!v.is_number()) {
    return proto::FieldError{
        "bad_type",
        std::string(field) + " must be a number (" + unit + "), got " + proto::json_type_name(v),
        field};
  }
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) {
    std::ostringstream m;
    m << field << " must be from " << lo << " to " << hi << " " << unit << ", got " << x;
    return proto::FieldError{"out_of_range", m.str(), field};
  }
  out = x;
  return std::nullopt;
}

// How the camera sits on the hull: the built-in cameras' mounts (CameraMount), by id.
vehicle::sim::render::CameraMount mount_for(const std::string& camera) {
  return camera == "wide" ? vehicle::sim::render::CameraMount::wide()
                          : vehicle::sim::render::CameraMount::front();
}

}  // namespace

PhotosphereService::PhotosphereService(net::io_context& ioc, VehicleGateway& gateway, WsHub& hub,
                                       vehicle::media::CameraSet& cameras, const ServerConfig& cfg)
    : ioc_(ioc),
      gateway_(gateway),
      hub_(hub),
      cameras_(cameras),
      store_(cfg.photosphere_dir),
      max_width_(cfg.photosphere_max_width),
      timer_(ioc),
      worker_(
          store_,
          [this, alive = std::weak_ptr<bool>(alive_)](const std::string& id, std::string_view stage,
                                                      double f) {
            net::post(ioc_, [this, alive, id, stage = std::string(stage), f] {
              if (!alive.expired()) on_progress(id, stage, f);
            });
          },
          [this, alive = std::weak_ptr<bool>(alive_)](const std::string& id, bool ok,
                                                      const std::string& error, const json& m) {
            net::post(ioc_, [this, alive, id, ok, error, m] {
              if (!alive.expired()) on_done(id, ok, error, m);
            });
          }) {}

PhotosphereService::~PhotosphereService() {
  stop();
}

void PhotosphereService::stop() {
  if (!alive_) return;
  timer_.cancel();
  if (current_.phase == Phase::kSweeping) {
    ControlCommand c;
    c.kind = ControlCommand::Kind::kAbortSweep;
    gateway_.command(c, [](const ControlEvent&) {});
  }
  alive_.reset();
  worker_.stop();
}

http::status PhotosphereService::status_for(const proto::FieldError& e) {
  if (e.code == "camera_not_found") return http::status::not_found;
  if (e.code == "bad_type" || e.code == "out_of_range" || e.code == "unknown_field" ||
      e.code == "bad_sweep") {
    return http::status::bad_request;
  }
  if (e.code == "busy" || e.code == "timeout") return http::status::service_unavailable;
  return http::status::conflict;  // sweep_running, stitching, not_armed, no_position, no_sweep...
}

void PhotosphereService::start(const json& body, Done done) {
  for (const auto& [key, value] : body.items()) {
    if (key != "camera" && key != "rate_deg_s" && key != "step_deg") {
      done(proto::FieldError{
          "unknown_field",
          "unknown field '" + key + "'; a sweep takes camera, rate_deg_s, step_deg", key});
      return;
    }
  }
  std::string camera = "front";
  if (body.contains("camera")) {
    if (!body["camera"].is_string()) {
      done(proto::FieldError{"bad_type", "camera must be a camera id such as \"front\"", "camera"});
      return;
    }
    camera = body["camera"].get<std::string>();
  }
  vehicle::control::YawSweepConfig sweep;
  double rate = sweep.rate_rad_s / kDeg, step = sweep.step_rad / kDeg;
  if (auto e = read_number(body, "rate_deg_s", 0.5, 30, "deg/s", rate)) return done(e);
  if (auto e = read_number(body, "step_deg", 1, 90, "deg", step)) return done(e);
  if (current_.phase == Phase::kStarting || current_.phase == Phase::kSweeping) {
    done(proto::FieldError{"sweep_running",
                           "a photosphere sweep is already running: abort it first "
                           "(DELETE /api/v1/photosphere)",
                           ""});
    return;
  }
  if (current_.phase == Phase::kStitching) {
    done(proto::FieldError{"stitching",
                           "the previous photosphere is still being stitched: wait until it is "
                           "done (a few seconds)",
                           ""});
    return;
  }
  auto* frames =
      cameras_.branch<vehicle::media::FrameBranch>(camera, vehicle::media::CameraSet::kFrames);
  auto* pipe = cameras_.pipeline(camera);
  if (frames == nullptr || pipe == nullptr) {
    done(proto::FieldError{"camera_not_found",
                           "no working camera '" + camera + "'; the cameras are " +
                               cameras_.ids_text() + " (GET /api/v1/cameras)",
                           "camera"});
    return;
  }
  if (const auto* feed = pipe->synthetic_feed(); feed != nullptr && !feed->showing_world()) {
    done(proto::FieldError{"camera_not_ready",
                           "camera '" + camera +
                               "' still shows a stand-in while the simulated seabed is prepared: "
                               "try again in a few seconds",
                           "camera"});
    return;
  }
  vehicle::media::capture::LatestFrame::Frame f;
  if (!frames->latest().read(f)) {
    done(proto::FieldError{
        "camera_no_frame",
        "camera '" + camera + "' has sent no frame yet: check it in GET /api/v1/cameras",
        "camera"});
    return;
  }
  vehicle::control::ControlSnapshot snap;
  const std::uint32_t baseline = gateway_.snapshot(snap) ? snap.sweep_id : 0;
  sweep.rate_rad_s = rate * kDeg;
  sweep.step_rad = step * kDeg;
  current_ = Current{};
  current_.phase = Phase::kStarting;
  current_.camera = camera;
  current_.rate_deg_s = rate;
  current_.step_deg = step;
  intrinsics_ = pipe->intrinsics();
  frames_.clear();
  history_.clear();
  owed_ = 0;
  last_taken_ns_ = 0;
  ControlCommand c;
  c.kind = ControlCommand::Kind::kStartSweep;
  c.sweep = sweep;
  std::weak_ptr<bool> alive = alive_;
  gateway_.command(c, [this, alive, baseline, done](const ControlEvent& e) {
    if (alive.expired()) return;
    if (!e.ok) {
      current_.phase = Phase::kIdle;
      done(proto::FieldError{std::string(e.code_str()), std::string(e.message_str()), ""});
      return;
    }
    current_.phase = Phase::kSweeping;
    current_.started_utc_us = gateway_.clock().now_utc_us();
    tracker_.emplace(baseline);
    std::cerr << "scorpiond: photosphere sweep started on camera '" << current_.camera << "' at "
              << current_.rate_deg_s << " deg/s, a frame every " << current_.step_deg << " deg"
              << std::endl;
    broadcast();
    poll();
    done(std::nullopt);
  });
}

void PhotosphereService::abort(Done done) {
  if (current_.phase != Phase::kSweeping) {
    done(proto::FieldError{"no_sweep", "no photosphere sweep is running", ""});
    return;
  }
  ControlCommand c;
  c.kind = ControlCommand::Kind::kAbortSweep;
  gateway_.command(c, [done](const ControlEvent& e) {
    if (e.ok) {
      done(std::nullopt);
    } else {
      done(proto::FieldError{std::string(e.code_str()), std::string(e.message_str()), ""});
    }
  });
}

void PhotosphereService::poll() {
  if (current_.phase != Phase::kSweeping || !tracker_) return;
  vehicle::control::ControlSnapshot snap;
  if (gateway_.snapshot(snap)) {
    SweepTracker::Sample s;
    s.sweep_id = snap.sweep_id;
    s.state = snap.sweep_state;
    s.frames_due = snap.sweep_frames_due;
    s.frame_count = snap.sweep_frame_count;
    s.turned_rad = snap.sweep_turned_rad;
    s.progress = snap.sweep_progress;
    s.reason = std::string(snap.sweep_reason.data());
    history_.add({snap.state.t_mono_ns, snap.state.attitude_wxyz, snap.state.position_ned});
    // Each frame due is owed its own picture, taken at or after the oldest owed came due: a
    // camera that lags a step (a loaded machine) gives two pictures close together rather
    // than a sweep a frame short.
    const int newly = tracker_->update(s);
    if (newly > 0 && owed_ == 0) pending_after_ns_ = snap.state.t_mono_ns;
    owed_ += newly;
    bool due = newly > 0;
    if (owed_ > 0 && grab_pending()) due = true;
    current_.frames = static_cast<int>(frames_.size());
    current_.frame_count = tracker_->frame_count();
    current_.turned_deg = tracker_->turned_deg();
    current_.sweep_progress = tracker_->progress();
    const std::int64_t now = gateway_.clock().now_mono_ns();
    // The last frame is grabbed before the sweep ends (it arrives within a camera period or
    // two; a camera that stalls longer gives it up after 1 s).
    if (tracker_->finished() &&
        (owed_ == 0 || snap.state.t_mono_ns - pending_after_ns_ > 1'000'000'000)) {
      owed_ = 0;
      finish_sweep();
      return;
    }
    if (due || now - last_broadcast_ns_ > 250'000'000) broadcast();
  }
  timer_.expires_after(std::chrono::milliseconds(10));
  std::weak_ptr<bool> alive = alive_;
  timer_.async_wait([this, alive](error_code ec) {
    if (!ec && !alive.expired()) poll();
  });
}

bool PhotosphereService::grab_pending() {
  auto* branch = cameras_.branch<vehicle::media::FrameBranch>(current_.camera,
                                                              vehicle::media::CameraSet::kFrames);
  vehicle::media::capture::LatestFrame::Frame f;
  if (branch == nullptr || !branch->latest().read(f)) return false;
  const std::int64_t t = f.info.t_capture_mono_ns;
  if (t != 0 && t < pending_after_ns_) return false;  // captured before it came due: wait
  if (t != 0 && t <= last_taken_ns_) return false;    // taken already: wait for the next
  // A frame without a capture time gets the newest attitude.
  auto pose = history_.at(t != 0 ? t : history_.newest_ns());
  if (!pose) {
    if (t <= history_.newest_ns()) return false;
    pose = history_.at(history_.newest_ns());  // captured after the newest sample: near enough
    if (!pose) return false;
  }
  vehicle::sim::TruthPose truth;
  truth.position_ned = pose->position_ned;
  truth.attitude_wxyz = pose->attitude_wxyz;
  const auto cam = mount_for(current_.camera).camera_pose(truth);
  CapturedFrame cf;
  if (!cam || !vehicle::media::capture::SampleImage::to_i420(f.sample.get(), cf.i420)) {
    return false;
  }
  cf.r_world_cam = cam->r_world_cam;
  frames_.push_back(std::move(cf));
  last_taken_ns_ = t;
  if (--owed_ > 0) pending_after_ns_ = t;  // the next owed takes a later picture
  return true;
}

void PhotosphereService::finish_sweep() {
  if (tracker_->state() == SweepTracker::State::kAborted) {
    current_.phase = Phase::kAborted;
    current_.reason = tracker_->reason().empty() ? "aborted" : tracker_->reason();
    frames_.clear();
    tracker_.reset();
    std::cerr << "scorpiond: photosphere sweep aborted (" << current_.reason << ")" << std::endl;
    broadcast();
    return;
  }
  tracker_.reset();
  std::string error;
  const auto id = store_.create(current_.started_utc_us, error);
  if (!id) {
    current_.phase = Phase::kFailed;
    current_.error = error;
    frames_.clear();
    broadcast();
    return;
  }
  current_.id = *id;
  current_.phase = Phase::kStitching;
  current_.stage = "frames";
  StitchJob job;
  job.id = *id;
  job.frames = std::move(frames_);
  frames_.clear();
  job.camera = intrinsics_;
  job.max_width = max_width_;
  job.meta = {{"camera", current_.camera},
              {"rate_deg_s", current_.rate_deg_s},
              {"step_deg", current_.step_deg},
              {"turned_deg", current_.turned_deg},
              {"started_utc_us", current_.started_utc_us},
              {"finished_utc_us", gateway_.clock().now_utc_us()}};
  worker_.submit(std::move(job));
  broadcast();
}

void PhotosphereService::on_progress(const std::string& id, const std::string& stage,
                                     double fraction) {
  if (current_.phase != Phase::kStitching || current_.id != id) return;
  const bool changed = stage != current_.stage || fraction - current_.stitch_progress >= 0.02;
  current_.stage = stage;
  current_.stitch_progress = fraction;
  if (changed) broadcast();
}

void PhotosphereService::on_done(const std::string& id, bool ok, const std::string& error,
                                 const json& meta) {
  if (current_.id != id) return;
  current_.phase = ok ? Phase::kDone : Phase::kFailed;
  current_.error = error;
  current_.stitch_progress = ok ? 1.0 : current_.stitch_progress;
  current_.result = meta;
  current_.result["id"] = id;
  if (ok) current_.result["url"] = PhotosphereStore::pano_url(id);
  std::cerr << "scorpiond: photosphere " << id << (ok ? " stitched" : " failed: " + error)
            << std::endl;
  broadcast();
}

json PhotosphereService::status_json() const {
  const auto& c = current_;
  json j = {{"type", "photosphere"},
            {"state", phase_name(static_cast<std::uint8_t>(c.phase))},
            {"camera", c.camera},
            {"rate_deg_s", c.rate_deg_s},
            {"step_deg", c.step_deg},
            {"turned_deg", c.turned_deg},
            {"sweep_progress", c.sweep_progress},
            {"frames", c.frames},
            {"frame_count", c.frame_count},
            {"stage", c.stage},
            {"stitch_progress", c.stitch_progress}};
  if (!c.id.empty()) j["id"] = c.id;
  if (!c.reason.empty()) j["reason"] = c.reason;
  if (!c.error.empty()) j["error"] = c.error;
  if (c.phase == Phase::kDone) j["photosphere"] = c.result;
  return j;
}

void PhotosphereService::broadcast() {
  last_broadcast_ns_ = gateway_.clock().now_mono_ns();
  hub_.broadcast(status_json());
}

bool PhotosphereService::handle(const Request& req, const std::string& path,
                                const RestApi::Respond& respond) {
  const std::string method(req.method_string());
  auto not_allowed = [&](const char* allow) {
    auto r = error_json(
        req, http::status::method_not_allowed,
        {"method_not_allowed", method + " is not allowed on " + path + "; allowed: " + allow, ""});
    r.set(http::field::allow, allow);
    respond(std::move(r));
  };
  if (path == kSweep) {
    if (method == "GET") {
      respond(json_response(req, http::status::ok, status_json().dump()));
      return true;
    }
    if (method != "POST" && method != "DELETE") {
      not_allowed("GET, POST, DELETE");
      return true;
    }
    // The sweep moves the vehicle: the pilot's lease is needed, as for every command.
    auto& lease = gateway_.lease();
    if (auto e = lease.check_token(bearer_token(req))) {
      respond(error_json(
          req, e->code == "pilot_taken" ? http::status::conflict : http::status::unauthorized, *e));
      return true;
    }
    lease.input_received(gateway_.clock().now_mono_ns());
    std::weak_ptr<bool> alive = alive_;
    auto answer = [this, alive, req, respond](const std::optional<proto::FieldError>& e) {
      if (e) {
        respond(error_json(req, status_for(*e), *e));
      } else if (!alive.expired()) {
        respond(json_response(req, http::status::ok, status_json().dump()));
      }
    };
    if (method == "DELETE") {
      abort(answer);
      return true;
    }
    json body = json::object();
    if (!req.body().empty()) {
      body = json::parse(req.body(), nullptr, false);
      if (body.is_discarded() || !body.is_object()) {
        respond(error_json(req, http::status::bad_request,
                           {"bad_json",
                            "the body must be a JSON object such as {\"camera\": "
                            "\"front\", \"rate_deg_s\": 5}",
                            ""}));
        return true;
      }
    }
    start(body, answer);
    return true;
  }
  if (path == kList) {
    if (method != "GET") {
      not_allowed("GET");
      return true;
    }
    respond(json_response(req, http::status::ok, json{{"photospheres", store_.list()}}.dump()));
    return true;
  }
  const std::string prefix = std::string(kList) + "/";
  constexpr std::string_view kJpg = ".jpg";
  if (path.rfind(prefix, 0) != 0) return false;
  if (method != "GET") {
    not_allowed("GET");
    return true;
  }
  const std::string rest = path.substr(prefix.size());
  if (rest.size() <= kJpg.size() || rest.compare(rest.size() - kJpg.size(), kJpg.size(), kJpg)) {
    respond(error_json(req, http::status::not_found,
                       {"not_found",
                        "no such path: " + path +
                            " (a photosphere's picture is /api/v1/photospheres/<id>.jpg; GET "
                            "/api/v1/photospheres lists them)",
                        "id"}));
    return true;
  }
  serve_pano(req, rest.substr(0, rest.size() - kJpg.size()), respond);
  return true;
}

void PhotosphereService::serve_pano(const Request& req, const std::string& id,
                                    const RestApi::Respond& respond) {
  const auto file = store_.pano_path(id);
  std::string bytes;
  if (file) {
    std::ifstream in(*file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (bytes.empty()) {
    respond(error_json(
        req, http::status::not_found,
        {"not_found", "no photosphere '" + id + "'; GET /api/v1/photospheres lists them", "id"}));
    return;
  }
  Response res{http::status::ok, req.version()};
  res.set(http::field::server, "scorpiond");
  res.set(http::field::content_type, "image/jpeg");
  res.set(http::field::cache_control, "max-age=3600");  // a photosphere never changes
  res.keep_alive(req.keep_alive());
  res.body() = std::move(bytes);
  res.prepare_payload();
  respond(std::move(res));
}

}  // namespace scorpion::server::photosphere
