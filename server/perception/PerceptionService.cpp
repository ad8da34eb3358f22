#include "server/perception/PerceptionService.hpp"

#include <boost/asio/post.hpp>
#include <iostream>

#include "proto/DetectionsMessage.hpp"
#include "proto/ServerMessages.hpp"
#include "server/RestApi.hpp"
#include "server/WsHub.hpp"
#include "vehicle/media/FrameStamp.hpp"
#include "vehicle/perception/BrightBlobDetector.hpp"
#include "vehicle/perception/TruthDetector.hpp"
#include "vehicle/perception/TruthLogSource.hpp"
#include "vehicle/perception/cracks/CrackDetector.hpp"
#include "vehicle/perception/dnn/ShippedModel.hpp"
#include "vehicle/perception/dnn/YoloDetector.hpp"
#include "vehicle/perception/markers/MarkerDetector.hpp"

namespace scorpion::server::perception {

namespace vp = vehicle::perception;
using vehicle::media::capture::CameraConfig;
using vehicle::media::capture::CameraKind;

PerceptionService::PerceptionService(net::io_context& ioc, WsHub& hub,
                                     vehicle::media::CameraSet& cameras)
    : ioc_(ioc), hub_(hub), cameras_(cameras) {}

PerceptionService::~PerceptionService() {
  stop();
}

void PerceptionService::start(const std::vector<CameraConfig>& cameras,
                              const PerceptionConfig& perception,
                              const vehicle::measure::KnownSizes& known_sizes) {
  for (const auto& cfg : cameras) {
    auto* pipe = cameras_.pipeline(cfg.id);
    if (pipe == nullptr) continue;  // failed to build: the video service reported why
    std::vector<std::unique_ptr<vp::Detector>> detectors;
    if (auto truth = cameras_.truth(cfg.id)) {
      detectors.push_back(std::make_unique<vp::TruthDetector>(
          std::make_shared<vp::TruthLogSource>(std::move(truth))));
    }
    if (cfg.kind == CameraKind::kTest && cfg.pattern == "ball") {
      // The seq stamp's band is skipped: its white blocks are not the ball.
      detectors.push_back(
          std::make_unique<vp::BrightBlobDetector>(vehicle::media::FrameStamp::seq().band_rows()));
    }
    for (const auto& name : pixel_detectors_for(cfg, perception)) {
      if (name == "markers") detectors.push_back(std::make_unique<vp::markers::MarkerDetector>());
      if (name == "cracks") detectors.push_back(std::make_unique<vp::cracks::CrackDetector>());
    }
    Live live;
    vp::DetectorWorker::Prepare prepare;
    const auto it = perception.find(cfg.id);
    const auto yolo_config = yolo_for(cfg, perception, vp::dnn::ShippedModel::default_dir());
    if (it != perception.end() || yolo_config) {
      live.preprocess = std::make_shared<vp::preprocess::Preprocessor>(
          it != perception.end() ? it->second.preprocess : vp::preprocess::PreprocessConfig{});
      prepare = [pre = live.preprocess](vehicle::image::Frame& f) { pre->apply(f); };
      std::unique_ptr<vp::Detector> yolo;
      if (yolo_config) {
        std::string why;
        yolo = vp::dnn::YoloDetector::load(*yolo_config, why);
        // Start-up goes on without it: the camera, its other detectors and the vehicle matter
        // more than one model, which can be chosen again over REST.
        if (!yolo) {
          std::cerr << "scorpiond: camera " << cfg.id << ": no YOLO detector (" << why
                    << "); the other detectors run. Make the model with "
                       "package-scripts/train-detector.sh or set perception."
                    << cfg.id << ".yolo.model\n";
        }
        if (yolo) live.yolo_config = yolo_config;
        configured_models_.push_back(*yolo_config);
      }
      auto slot =
          std::make_unique<vp::SwappableDetector>(vp::dnn::YoloDetector::kName, std::move(yolo));
      live.yolo = slot.get();
      detectors.push_back(std::move(slot));
    }
    if (detectors.empty()) continue;
    auto& tracking = tracking_[cfg.id];
    tracking = std::make_unique<CameraTracking>();
    // Ranges from the camera's own model (the simulator's cameras: the renderer's lens); used
    // on the worker's thread only.
    auto ranger =
        std::make_shared<vehicle::measure::DetectionRanger>(pipe->intrinsics(), known_sizes);
    auto worker = std::make_unique<vp::DetectorWorker>(
        cfg.id, pipe->intrinsics(), std::move(detectors),
        [this, pipe, ranger, t = tracking.get()](const vp::DetectorWorker::Result& r) {
          // Ranges and track ids before anything leaves: the overlay, /ws, the log and the
          // counts agree.
          vp::DetectorWorker::Result tracked = r;
          ranger->annotate(tracked.detections, tracked.width, tracked.height);
          {
            const std::lock_guard lock(t->mu);
            t->tracker.update(tracked.detections, tracked.info.t_capture_mono_ns);
          }
          pipe->set_detections(tracked.info, tracked.detections);
          if (!tracked.detections.empty()) {
            std::shared_ptr<recording::DetectionLog> log;
            {
              const std::lock_guard lock(log_mu_);
              log = log_;
            }
            if (log) log->push(tracked.camera, tracked.info, tracked.detections);
          }
          publish(tracked);
        },
        std::move(prepare));
    auto* w = worker.get();
    live.worker = w;
    live_[cfg.id] = std::move(live);
    workers_.push_back(std::move(worker));
    cameras_.set_frame_consumer(
        cfg.id, [w](const vehicle::image::FrameInfo& info, const cv::Mat& i420,
                    const vehicle::image::CameraIntrinsics&) { w->offer_packed_i420(i420, info); });
  }
}

void PerceptionService::publish(const vp::DetectorWorker::Result& r) {
  // Built on the worker's thread (it is the one with time for it), sent on the network's.
  auto msg = std::make_shared<nlohmann::json>(
      proto::detections_message(r.camera, r.info, r.width, r.height, r.detections));
  const bool any = !r.detections.empty();
  std::weak_ptr<bool> alive = alive_;
  net::post(ioc_, [this, alive, camera = r.camera, any, msg] {
    if (alive.expired()) return;
    // Every frame with something in view, and the first empty one after (to clear overlays).
    bool& had = had_detections_[camera];
    if (any || had) hub_.broadcast_detections(camera, *msg);
    had = any;
    latest_[camera] = msg;
  });
}

void PerceptionService::latest_detections(const Request& req, const std::string& camera,
                                          const Respond& respond) {
  const auto error = [&](http::status status, const char* code, const std::string& message) {
    respond(json_response(req, status,
                          proto::rest_error(proto::FieldError{code, message, "camera"}).dump()));
  };
  if (live_.find(camera) == live_.end()) {
    error(http::status::not_found, "not_found",
          "camera '" + camera +
              "' runs no detectors: GET /api/v1/perception lists the cameras that do");
    return;
  }
  const auto it = latest_.find(camera);
  if (it == latest_.end()) {
    error(http::status::service_unavailable, "no_detections_yet",
          "camera '" + camera + "' has not finished a frame yet: ask again in a second");
    return;
  }
  respond(json_response(req, http::status::ok, it->second->dump()));
}

nlohmann::json PerceptionService::counts_json() const {
  nlohmann::json cameras = nlohmann::json::object();
  nlohmann::json total = nlohmann::json::object();
  for (const auto& [camera, t] : tracking_) {
    const std::lock_guard lock(t->mu);
    nlohmann::json per_detector = nlohmann::json::object();
    for (const auto& [detector, classes] : t->tracker.counts()) {
      per_detector[detector] = classes;
      nlohmann::json& sum = total[detector];
      if (!sum.is_object()) sum = nlohmann::json::object();
      for (const auto& [cls, n] : classes) sum[cls] = sum.value(cls, 0) + n;
    }
    cameras[camera] = {{"counts", per_detector}, {"live_tracks", t->tracker.live_tracks()}};
  }
  return {{"cameras", cameras}, {"total", total}};
}

void PerceptionService::reset_counts() {
  for (const auto& [camera, t] : tracking_) {
    const std::lock_guard lock(t->mu);
    t->tracker.reset();
  }
}

void PerceptionService::set_detection_log(std::shared_ptr<recording::DetectionLog> log) {
  const std::lock_guard lock(log_mu_);
  log_ = std::move(log);
}

void PerceptionService::stop() {
  for (auto& t : loaders_) t.join();
  loaders_.clear();
  for (const auto& w : workers_) cameras_.set_frame_consumer(w->camera(), {});
  for (auto& w : workers_) w->stop();
  live_.clear();
  workers_.clear();
  alive_.reset();
}

}  // namespace scorpion::server::perception
