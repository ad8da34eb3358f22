#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/Net.hpp"
#include "server/perception/PerceptionConfig.hpp"
#include "server/recording/DetectionLog.hpp"
#include "vehicle/media/CameraSet.hpp"
#include "vehicle/media/capture/CameraConfig.hpp"
#include "vehicle/perception/DetectorWorker.hpp"
#include "vehicle/perception/SwappableDetector.hpp"
#include "vehicle/perception/preprocess/Preprocessor.hpp"
#include "vehicle/perception/tracking/Tracker.hpp"

namespace scorpion::server {
class WsHub;
}  // namespace scorpion::server

namespace scorpion::server::perception {

// Perception on the network side: one DetectorWorker per camera that has detectors, fed from
// the camera's frame branch (newest frame wins, on the worker's own thread), whose results are
// tracked, ranged where their class has a known size (perception.known_sizes_m), and go back
// to the camera for the burned-in overlay and, as `detections` messages built in proto/,
// to every /ws client. Which detectors a camera gets: the simulator's ground truth ("truth")
// for a synthetic camera, the bright-blob detector ("blob") for the test camera's ball, the
// pixel detectors ("markers", "cracks"; by default on every camera but test patterns, else as
// the camera's `perception.<id>.detectors` says), and for a camera named in the `perception`
// section its pre-processing and a YOLO slot ("yolo") whose model can be chosen while running
// (GET /api/v1/perception, PUT .../{camera}/preprocess and .../{camera}/yolo).
class PerceptionService {
 public:
  PerceptionService(net::io_context& ioc, WsHub& hub, vehicle::media::CameraSet& cameras);
  ~PerceptionService();  // stop()
  PerceptionService(const PerceptionService&) = delete;
  PerceptionService& operator=(const PerceptionService&) = delete;

  // After the cameras were added to the set (their pipelines may already play).
  // known_sizes: the classes whose detections get a range (vehicle/measure/DetectionRanger).
  void start(const std::vector<vehicle::media::capture::CameraConfig>& cameras,
             const PerceptionConfig& perception = {},
             const vehicle::measure::KnownSizes& known_sizes = {});
  // The perception routes under /api/v1/perception; false when path is not one of them.
  using Respond = std::function<void(Response)>;
  bool handle(const Request& req, const std::string& path, const Respond& respond);
  // Detaches from the frame branches and joins the workers; before the pipelines stop.
  void stop();

  // A camera's live settings, for REST and /ws alike (network thread): settings is the body of
  // PUT .../{camera}/preprocess or .../yolo. done (on the network thread; at once, or after the
  // model was loaded off it) gets the settings in force, or the error: "not_found" (no such
  // camera with perception settings), "bad_json", a field's error, or "model_refused".
  using Done =
      std::function<void(const std::optional<proto::FieldError>& error, const nlohmann::json&)>;
  void set_preprocess(const std::string& camera, const nlohmann::json& settings, const Done& done);
  void set_yolo(const std::string& camera, const nlohmann::json& settings, const Done& done);

  // Distinct objects seen per camera, detector and class since the start or the last reset
  // (`GET /api/v1/detections/counts`); any thread.
  [[nodiscard]] nlohmann::json counts_json() const;
  void reset_counts();  // a new dive
  // GET /api/v1/detections/{camera}: the newest detections message of a camera with
  // detectors, as /ws sends it (its t_capture_us tells its age). Network thread.
  void latest_detections(const Request& req, const std::string& camera, const Respond& respond);
  // The dive's detection log, or none: every camera's tracked results go to it as well, on the
  // workers' threads (the log never makes them wait). Any thread.
  void set_detection_log(std::shared_ptr<recording::DetectionLog> log);

 private:
  void publish(const vehicle::perception::DetectorWorker::Result& r);
  // A camera's live perception settings (network thread; the parts they point at are
  // thread-safe).
  struct Live {
    std::shared_ptr<vehicle::perception::preprocess::Preprocessor> preprocess;
    vehicle::perception::SwappableDetector* yolo = nullptr;  // owned by the camera's worker
    std::optional<vehicle::perception::dnn::YoloConfig> yolo_config;  // the model in service
    const vehicle::perception::DetectorWorker* worker = nullptr;
  };
  nlohmann::json status_json() const;
  // The .onnx files beside the models the configuration named, each with its class names file.
  [[nodiscard]] nlohmann::json models_json() const;
  // The camera's live settings when it has them and settings is an object; else done has the
  // error (not_found naming the camera, bad_json) and the answer is null.
  Live* find_live(const std::string& camera, const nlohmann::json& settings, const char* what,
                  const Done& done);

  // A camera's tracker: updated on its worker's thread, its counts read on the network's.
  struct CameraTracking {
    mutable std::mutex mu;
    vehicle::perception::tracking::Tracker tracker;
  };

  net::io_context& ioc_;
  WsHub& hub_;
  vehicle::media::CameraSet& cameras_;
  std::vector<std::unique_ptr<vehicle::perception::DetectorWorker>> workers_;
  std::map<std::string, bool> had_detections_;  // network thread: per camera
  // The newest detections message per camera, empty or not (GET /api/v1/detections/{camera}).
  // Network thread.
  std::map<std::string, std::shared_ptr<const nlohmann::json>> latest_;
  std::map<std::string, Live> live_;  // network thread: per camera with a worker
  std::map<std::string, std::unique_ptr<CameraTracking>> tracking_;  // built in start()
  std::vector<std::thread> loaders_;  // model loads (never on the network thread)
  std::vector<vehicle::perception::dnn::YoloConfig> configured_models_;  // from start()
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
  std::mutex log_mu_;  // held for a pointer copy only
  std::shared_ptr<recording::DetectionLog> log_;
};

}  // namespace scorpion::server::perception
