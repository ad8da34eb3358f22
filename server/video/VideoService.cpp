#include "server/video/VideoService.hpp"

#include <boost/asio/post.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "proto/ServerMessages.hpp"
#include "server/RestApi.hpp"
#include "server/VehicleGateway.hpp"
#include "server/WsHub.hpp"
#include "server/video/MeasureRequest.hpp"
#include "server/video/MeasurementJson.hpp"
#include "server/video/MjpegSession.hpp"
#include "vehicle/core/Euler.hpp"
#include "vehicle/media/capture/SampleImage.hpp"

namespace scorpion::server::video {

using nlohmann::json;
using vehicle::media::capture::CameraPipeline;
using vehicle::safety::AlertSeverity;

namespace {

std::string target_path(const Request& req) {
  std::string t(req.target());
  if (const auto q = t.find('?'); q != std::string::npos) t.resize(q);
  return t;
}

bool wants_overlay(const Request& req) {
  const std::string t(req.target());
  const auto q = t.find('?');
  return q != std::string::npos && t.find("overlay=1", q) != std::string::npos;
}

Response error_response(const Request& req, http::status st, const std::string& code,
                        const std::string& message) {
  return json_response(req, st, proto::rest_error({code, message, ""}).dump());
}

// "/video/front.mjpg" -> "front"; "" when the path is not a stream.
std::string stream_camera(const std::string& path) {
  constexpr std::string_view kPre = "/video/", kExt = ".mjpg";
  if (path.size() <= kPre.size() + kExt.size() || path.rfind(kPre, 0) != 0) return {};
  if (path.compare(path.size() - kExt.size(), kExt.size(), kExt) != 0) return {};
  const std::string id = path.substr(kPre.size(), path.size() - kPre.size() - kExt.size());
  return id.find('/') == std::string::npos ? id : std::string();
}

}  // namespace

VideoService::VideoService(net::io_context& ioc, WsHub& hub, VehicleGateway& gateway,
                           const vehicle::core::Clock& clock, vehicle::media::CameraSet& cameras,
                           std::string calibration_dir)
    : ioc_(ioc),
      hub_(hub),
      calibration_(std::move(calibration_dir)),
      gateway_(gateway),
      clock_(clock),
      cameras_(cameras),
      freeze_timer_(ioc) {}

VideoService::~VideoService() {
  stop();
}

void VideoService::start(const std::vector<vehicle::media::capture::CameraConfig>& cameras,
                         const vehicle::sim::camera::SyntheticViewFactory& views,
                         vehicle::sim::camera::SyntheticFeed::PoseSource pose) {
  for (const auto& cfg : cameras) {
    std::unique_ptr<vehicle::sim::camera::SyntheticFeed> synthetic;
    if (cfg.kind == vehicle::media::capture::CameraKind::kSynthetic && views) {
      if (auto view = views(cfg.id, cfg.intrinsics())) {
        synthetic = std::make_unique<vehicle::sim::camera::SyntheticFeed>(std::move(view), pose,
                                                                          clock_, cfg.fps);
      }
    }
    std::string error;
    auto* p = cameras_.add(cfg, std::move(synthetic), error);
    auto feed = std::make_shared<CameraFeed>(cfg, p, error);
    if (p != nullptr && !attach_mjpeg(feed, error)) {
      feed = std::make_shared<CameraFeed>(cfg, nullptr, error);
    }
    feeds_.push_back(feed);
    if (!error.empty()) {
      // One camera that cannot be built does not stop the server (or the other camera).
      std::cerr << "scorpiond: " << error << std::endl;
      gateway_.raise_alert(AlertSeverity::kWarning, "camera_error", error);
      continue;
    }
    std::weak_ptr<bool> alive = alive_;
    auto* pipe = feed->pipeline();
    pipe->on_event([this, alive](const CameraPipeline::Event& e) {
      if (e.kind == CameraPipeline::Event::Kind::kPlaying) {
        std::cout << "scorpiond: " << e.message << std::endl;
        return;
      }
      const auto sev = e.kind == CameraPipeline::Event::Kind::kRecovered ? AlertSeverity::kInfo
                                                                         : AlertSeverity::kWarning;
      net::post(ioc_, [this, alive, sev, e] {
        if (alive.expired()) return;
        std::cerr << "scorpiond: " << e.message << std::endl;
        gateway_.raise_alert(sev, e.code, e.message);
      });
    });
    pipe->start();
    vehicle::media::capture::FreezeDetector::Config fc;
    // A raw sensor's noise changes every frame: a picture that stands still for 10 s is hung.
    // (Not for H.264 cameras, whose skipped blocks repeat a still scene exactly, nor for test
    // patterns, recordings and the noiseless renderer: for them only the motion rule.)
    if (cfg.kind == vehicle::media::capture::CameraKind::kV4l2 ||
        cfg.kind == vehicle::media::capture::CameraKind::kLibcamera) {
      fc.static_s = 10.0;
    }
    freeze_.emplace(cfg.id, vehicle::media::capture::FreezeDetector(fc));
  }
  watch_pictures();
}

void VideoService::watch_pictures() {
  vehicle::control::ControlSnapshot snap;
  vehicle::media::capture::FreezeDetector::Pose pose;
  if (gateway_.snapshot(snap)) {
    const auto& st = snap.state;
    if (st.position_valid) {
      pose.north_m = st.position_ned[0];
      pose.east_m = st.position_ned[1];
    }
    pose.down_m = st.depth_m;
    pose.heading_deg = vehicle::core::euler_zyx_from_quaternion(st.attitude_wxyz)[2] * 180.0 / M_PI;
  }
  const std::int64_t now = clock_.now_mono_ns();
  for (const auto& feed : feeds_) {
    auto* pipe = feed->pipeline();
    const auto it = freeze_.find(feed->id());
    if (pipe == nullptr || it == freeze_.end()) continue;
    auto& det = it->second;
    const auto change = det.update(now, pipe->counters().captured, pipe->newest_signature(), pose);
    const std::string code = "camera_frozen_" + feed->id();
    if (change == vehicle::media::capture::FreezeDetector::Change::kFroze) {
      char unchanged[32];
      std::snprintf(unchanged, sizeof unchanged, "%.1f", det.unchanged_s(now));
      const std::string msg = "camera '" + feed->id() + "' shows a frozen picture (unchanged for " +
                              unchanged +
                              " s while frames keep coming): do not fly on it; switch to the other "
                              "camera and check the camera's cable and driver";
      std::cerr << "scorpiond: " << msg << std::endl;
      gateway_.raise_condition(AlertSeverity::kWarning, code, msg, true);
    } else if (change == vehicle::media::capture::FreezeDetector::Change::kThawed) {
      gateway_.raise_condition(AlertSeverity::kInfo, code,
                               "camera '" + feed->id() + "' shows a live picture again", false);
    }
  }
  freeze_timer_.expires_after(std::chrono::milliseconds(200));
  std::weak_ptr<bool> alive = alive_;
  freeze_timer_.async_wait([this, alive](error_code ec) {
    if (!ec && !alive.expired()) watch_pictures();
  });
}

bool VideoService::set_camera_fault(const std::string& id, bool lost, bool on) {
  const auto feed = find(id);
  if (!feed || feed->pipeline() == nullptr) return false;
  auto* synthetic = feed->pipeline()->synthetic_feed();
  if (synthetic == nullptr) return false;
  if (lost) {
    synthetic->set_paused(on);
  } else {
    synthetic->set_frozen(on);
  }
  return true;
}

bool VideoService::attach_mjpeg(const std::shared_ptr<CameraFeed>& feed, std::string& error) {
  std::weak_ptr<CameraFeed> weak = feed;
  auto on_jpeg = [weak](const CameraFeed::EncodedFrame& f) {
    if (auto fd = weak.lock()) fd->publish(f);
  };
  vehicle::media::MjpegBranch* branches[2] = {nullptr, nullptr};
  for (const bool overlay : {false, true}) {
    auto* b = cameras_.attach(
        feed->id(),
        overlay ? vehicle::media::CameraSet::kMjpegOverlay : vehicle::media::CameraSet::kMjpeg,
        [&](CameraPipeline& cam) {
          return std::make_unique<vehicle::media::MjpegBranch>(cam, overlay, on_jpeg);
        },
        error);
    if (b == nullptr) return false;
    branches[overlay ? 1 : 0] = static_cast<vehicle::media::MjpegBranch*>(b);
  }
  feed->set_mjpeg(branches[0], branches[1]);
  return true;
}

void VideoService::stop() {
  alive_.reset();
  freeze_timer_.cancel();
  for (auto& w : viewers_) {
    if (auto v = w.lock()) v->shutdown();
  }
  viewers_.clear();
  measuring_.stop();  // a measurement in progress finishes; its answer is dropped
  measuring_.join();
  cameras_.stop();
}

std::shared_ptr<CameraFeed> VideoService::find(const std::string& id) const {
  for (const auto& f : feeds_) {
    if (f->id() == id) return f;
  }
  return nullptr;
}

bool VideoService::is_stream_request(const Request& req) {
  return req.method() == http::verb::get && !stream_camera(target_path(req)).empty();
}

void VideoService::start_stream(tcp::socket socket, const Request& req) {
  const auto feed = find(stream_camera(target_path(req)));
  error_code ec;
  const auto remote = socket.remote_endpoint(ec);
  const std::string peer =
      ec ? "unknown" : remote.address().to_string() + ":" + std::to_string(remote.port());
  if (!feed || !feed->pipeline()) {
    // Answer with the reason, then close: the caller handed us the socket.
    auto res = std::make_shared<Response>(
        feed ? error_response(req, http::status::service_unavailable, "camera_failed",
                              feed->build_error())
             : error_response(req, http::status::not_found, "camera_not_found",
                              "no camera '" + stream_camera(target_path(req)) +
                                  "'; GET /api/v1/cameras lists them"));
    res->keep_alive(false);
    auto sock = std::make_shared<tcp::socket>(std::move(socket));
    http::async_write(*sock, *res, [sock, res](error_code, std::size_t) {
      error_code e;
      sock->shutdown(tcp::socket::shutdown_both, e);
    });
    return;
  }
  auto viewer =
      std::make_shared<MjpegSession>(std::move(socket), feed, wants_overlay(req), peer, clock_);
  std::erase_if(viewers_, [](const auto& w) { return w.expired(); });
  viewers_.push_back(viewer);
  viewer->run(req);
}

void VideoService::handle_http(const Request& req, Respond respond) {
  const std::string path = target_path(req);
  constexpr std::string_view kPre = "/video/", kSnap = "/snapshot.jpg", kFrame = "/frame.jpg";
  for (const std::string_view suffix : {kSnap, kFrame}) {
    if (path.rfind(kPre, 0) != 0 || path.size() <= kPre.size() + suffix.size() ||
        path.compare(path.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string id = path.substr(kPre.size(), path.size() - kPre.size() - suffix.size());
    const auto feed = find(id);
    if (!feed) {
      respond(error_response(req, http::status::not_found, "camera_not_found",
                             "no camera '" + id + "'; GET /api/v1/cameras lists them"));
      return;
    }
    if (req.method() != http::verb::get) {
      respond(error_response(req, http::status::method_not_allowed, "method_not_allowed",
                             "only GET is allowed on " + path));
      return;
    }
    if (suffix == kFrame) {
      kept_frame(req, feed, std::move(respond));
    } else {
      snapshot(req, feed, wants_overlay(req), std::move(respond));
    }
    return;
  }
  respond(error_response(req, http::status::not_found, "not_found",
                         "no such video path: " + path +
                             " (streams are /video/<camera>.mjpg, snapshots "
                             "/video/<camera>/snapshot.jpg, kept frames "
                             "/video/<camera>/frame.jpg?seq=N)"));
}

std::optional<Response> VideoService::find_kept(const Request& req, const std::string& camera,
                                                vehicle::media::FrameBranch* frames,
                                                std::uint64_t seq, const std::string& field,
                                                vehicle::media::capture::FrameRing::Frame& out) {
  using Lookup = vehicle::media::capture::FrameRing::Lookup;
  const auto found = frames == nullptr ? Lookup::kEmpty
                     : seq == 0 ? (frames->ring().newest(out) ? Lookup::kFound : Lookup::kEmpty)
                                : frames->ring().find(seq, out);
  if (found == Lookup::kFound) return std::nullopt;
  const auto span =
      frames == nullptr ? vehicle::media::capture::FrameRing::Span{} : frames->ring().span();
  const auto seconds = frames == nullptr ? 0.0 : frames->ring().limits().max_age_ns / 1e9;
  const auto pinned = frames == nullptr ? 0 : frames->ring().limits().max_pinned;
  char kept_s[16];
  std::snprintf(kept_s, sizeof kept_s, "%.0f", seconds);
  const std::string which = field + " " + std::to_string(seq) + " of camera '" + camera + "'";
  const std::string now_kept =
      "seq " + std::to_string(span.oldest_seq) + "-" + std::to_string(span.newest_seq) + " now";
  switch (found) {
    case Lookup::kGone:
      return json_response(req, http::status::gone,
                           proto::rest_error({"frame_gone",
                                              which +
                                                  " is no longer kept: the server keeps the "
                                                  "last " +
                                                  kept_s + " s of frames (" + now_kept +
                                                  ") and the " + std::to_string(pinned) +
                                                  " frames last frozen (GET /video/" + camera +
                                                  "/frame.jpg?seq=N); freeze the picture again "
                                                  "and measure on it",
                                              field})
                               .dump());
    case Lookup::kNotYet:
      return json_response(
          req, http::status::not_found,
          proto::rest_error({"frame_not_found",
                             which + " was never captured: the newest is seq " +
                                 std::to_string(span.newest_seq) +
                                 " (seq counts from 1 again after a camera restart); give the "
                                 "seq of a frame shown (X-Frame-Seq)",
                             field})
              .dump());
    default:
      return error_response(
          req, http::status::service_unavailable, "camera_no_frame",
          "camera '" + camera + "' has no frame yet (see its status in GET /api/v1/cameras)");
  }
}

void VideoService::kept_frame(const Request& req, const std::shared_ptr<CameraFeed>& feed,
                              Respond respond) {
  // ?seq=N: that frame; no seq: the newest kept one.
  std::uint64_t seq = 0;
  const std::string t(req.target());
  if (const auto q = t.find('?'); q != std::string::npos) {
    const std::string query = "&" + t.substr(q + 1);
    if (const auto at = query.find("&seq="); at != std::string::npos) {
      const std::string v = query.substr(at + 5, query.find('&', at + 1) - at - 5);
      const bool digits =
          !v.empty() && v.size() <= 18 && v.find_first_not_of("0123456789") == std::string::npos;
      if (!digits || (seq = std::stoull(v)) == 0) {
        respond(json_response(
            req, http::status::bad_request,
            proto::rest_error({"bad_value",
                               "seq must be a frame's seq, a whole number from 1 (the X-Frame-Seq "
                               "of a frame shown); leave it out for the newest kept frame",
                               "seq"})
                .dump()));
        return;
      }
    }
  }
  auto* frames =
      cameras_.branch<vehicle::media::FrameBranch>(feed->id(), vehicle::media::CameraSet::kFrames);
  vehicle::media::capture::FrameRing::Frame kept;
  if (auto refused = find_kept(req, feed->id(), frames, seq, "seq", kept)) {
    respond(std::move(*refused));
    return;
  }
  // Shown to be measured on: kept while the operator clicks, beyond the ring's seconds.
  frames->ring().pin(kept.info.seq);
  // Encoding (a few ms) on the measuring thread, the answer back on the io_context.
  net::post(measuring_, [this, alive = std::weak_ptr<bool>(alive_), req, kept,
                         respond = std::move(respond)]() mutable {
    cv::Mat bgr;
    cv::cvtColor(kept.i420, bgr, cv::COLOR_YUV2BGR_I420);
    std::vector<std::uint8_t> jpeg;
    Response res;
    if (!cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, 92})) {
      res = error_response(req, http::status::internal_server_error, "encode_failed",
                           "the kept frame could not be encoded as JPEG");
    } else {
      res = Response{http::status::ok, req.version()};
      res.set(http::field::server, "scorpiond");
      res.set(http::field::content_type, "image/jpeg");
      res.set(http::field::cache_control, "no-store");
      res.set("X-Frame-Seq", std::to_string(kept.info.seq));
      res.set("X-Capture-Time-Us", std::to_string(kept.info.t_capture_utc_us));
      res.set("X-Rtp-Ts", std::to_string(kept.info.rtp_ts()));
      res.keep_alive(req.keep_alive());
      res.body().assign(jpeg.begin(), jpeg.end());
      res.prepare_payload();
    }
    net::post(ioc_, [alive, res = std::move(res), respond = std::move(respond)]() mutable {
      if (!alive.expired()) respond(std::move(res));
    });
  });
}

void VideoService::snapshot(const Request& req, const std::shared_ptr<CameraFeed>& feed,
                            bool overlay, Respond respond) {
  if (!feed->pipeline()) {
    respond(error_response(req, http::status::service_unavailable, "camera_failed",
                           feed->build_error()));
    return;
  }
  // The encoder runs for this snapshot; the first JPEG encoded after the request is the answer.
  struct Waiting {
    std::shared_ptr<CameraFeed> feed;
    bool overlay;
    Request req;
    Respond respond;
    net::steady_timer timer;
    bool done = false;
    std::uint64_t after = 0;
  };
  auto w = std::make_shared<Waiting>(
      Waiting{feed, overlay, req, std::move(respond), net::steady_timer(ioc_), false, 0});
  CameraFeed::EncodedFrame f;
  if (feed->latest(overlay, f, w->after) &&
      f.t_encode_mono_ns < clock_.now_mono_ns() - 200'000'000) {
    // An old JPEG from a past viewer: wait for a new one.
  } else if (w->after > 0) {
    w->after -= 1;  // a JPEG from the last 200 ms is fresh enough
  }
  feed->add_demand(overlay, 1);
  auto finish = [w](bool timed_out) {
    if (w->done) return;
    w->done = true;
    w->timer.cancel();
    w->feed->add_demand(w->overlay, -1);
    CameraFeed::EncodedFrame fr;
    std::uint64_t n = 0;
    if (timed_out || !w->feed->latest(w->overlay, fr, n)) {
      w->respond(error_response(w->req, http::status::service_unavailable, "camera_no_frame",
                                "camera '" + w->feed->id() +
                                    "' produced no frame within 3 s (see its status in GET "
                                    "/api/v1/cameras and the alerts)"));
      return;
    }
    Response res{http::status::ok, w->req.version()};
    res.set(http::field::server, "scorpiond");
    res.set(http::field::content_type, "image/jpeg");
    res.set(http::field::cache_control, "no-store");
    res.set("X-Frame-Seq", std::to_string(fr.info.seq));
    res.set("X-Capture-Time-Us", std::to_string(fr.info.t_capture_utc_us));
    res.set("X-Encode-Time-Us", std::to_string(fr.t_encode_utc_us));
    res.keep_alive(w->req.keep_alive());
    res.body() = *fr.jpeg;
    res.prepare_payload();
    w->respond(std::move(res));
  };
  w->timer.expires_after(std::chrono::seconds(3));
  w->timer.async_wait([finish](error_code ec) {
    if (!ec) finish(true);
  });
  feed->when_newer(overlay, w->after,
                   [this, finish] { net::post(ioc_, [finish] { finish(false); }); });
}

void VideoService::measure(const Request& req, Respond respond) {
  proto::FieldError error;
  const auto r = MeasureRequest::parse(req.body(), error);
  if (!r) {
    respond(json_response(req, http::status::bad_request, proto::rest_error(error).dump()));
    return;
  }
  const auto feed = find(r->camera);
  if (!feed) {
    std::string known;
    for (const auto& f : feeds_) known += (known.empty() ? "" : ", ") + f->id();
    respond(json_response(req, http::status::not_found,
                          proto::rest_error({"camera_not_found",
                                             "no camera '" + r->camera + "'; the cameras are: " +
                                                 (known.empty() ? "none configured" : known),
                                             "camera"})
                              .dump()));
    return;
  }
  auto* frames =
      cameras_.branch<vehicle::media::FrameBranch>(r->camera, vehicle::media::CameraSet::kFrames);
  vehicle::media::capture::LatestFrame::Frame latest;
  vehicle::media::capture::FrameRing::Frame kept;  // the frame named by frame_seq
  if (r->frame_seq) {
    if (auto refused = find_kept(req, r->camera, frames, *r->frame_seq, "frame_seq", kept)) {
      respond(std::move(*refused));
      return;
    }
  } else if (frames == nullptr || !frames->latest().read(latest)) {
    respond(error_response(
        req, http::status::service_unavailable, "camera_no_frame",
        "camera '" + r->camera + "' has no frame yet (see its status in GET /api/v1/cameras)"));
    return;
  }
  const auto published = calibration_.published(feed->config());
  // The measurement (colour conversion, refinement: a few ms) on the measuring thread; the
  // answer back on the io_context, unless the service stopped meanwhile.
  net::post(measuring_, [this, alive = std::weak_ptr<bool>(alive_), req, r = *r, latest, kept,
                         published, respond = std::move(respond)]() mutable {
    Response res;
    cv::Mat i420 = kept.i420, bgr;
    const auto& info = r.frame_seq ? kept.info : latest.info;
    if (!r.frame_seq && !vehicle::media::capture::SampleImage::to_i420(latest.sample.get(), i420)) {
      res = error_response(req, http::status::service_unavailable, "camera_no_frame",
                           "camera '" + r.camera + "': its newest frame could not be read");
    } else {
      cv::cvtColor(i420, bgr, cv::COLOR_YUV2BGR_I420);
      try {
        const auto m = vehicle::measure::FrameMeasurer(published.intrinsics)
                           .measure(bgr, r.reference, r.reference_length_m, r.targets, r.refine);
        json body = MeasurementJson::measurement(m);
        body["camera"] = r.camera;
        body["width"] = bgr.cols;
        body["height"] = bgr.rows;
        body["frame_seq"] = info.seq;
        body["t_capture_utc_us"] = info.t_capture_utc_us;
        body["frame"] = r.frame_seq ? "requested" : "newest";
        body["intrinsics_source"] = published.source;
        body["refine"] = r.refine;
        res = json_response(req, http::status::ok, body.dump());
      } catch (const std::invalid_argument& e) {
        // The measurer names "reference", "reference_length_m" or "targets[i]": the request's
        // ref.points, ref.length_m, targets[i].
        const std::string what = e.what();
        const std::string field = what.rfind("reference_length_m", 0) == 0 ? "ref.length_m"
                                  : what.rfind("reference", 0) == 0        ? "ref.points"
                                  : what.rfind("targets", 0) == 0
                                      ? what.substr(0, what.find_first_of(" :"))
                                      : "";
        res = json_response(req, http::status::bad_request,
                            proto::rest_error({"bad_request", what, field}).dump());
      }
    }
    net::post(ioc_, [alive, res = std::move(res), respond = std::move(respond)]() mutable {
      if (!alive.expired()) respond(std::move(res));
    });
  });
}

void VideoService::handle_rest(const Request& req, const std::string& path, Respond respond) {
  // path: /api/v1/cameras[/<id>[/stats]]
  const std::string rest = path.substr(std::string("/api/v1/cameras").size());
  if (rest.empty()) {
    json list = json::array();
    for (const auto& f : feeds_) list.push_back(f->info_json(calibration_));
    respond(json_response(req, http::status::ok, json{{"cameras", list}}.dump()));
    return;
  }
  std::string id = rest.substr(1);
  bool stats = false;
  if (const auto slash = id.find('/'); slash != std::string::npos) {
    stats = id.substr(slash) == "/stats";
    id.resize(slash);
  }
  const auto feed = find(id);
  if (!feed) {
    std::string known;
    for (const auto& f : feeds_) known += (known.empty() ? "" : ", ") + f->id();
    respond(error_response(
        req, http::status::not_found, "camera_not_found",
        "no camera '" + id + "'; the cameras are: " + (known.empty() ? "none configured" : known)));
    return;
  }
  respond(json_response(req, http::status::ok,
                        (stats ? feed->stats_json() : feed->info_json(calibration_)).dump()));
}

}  // namespace scorpion::server::video
