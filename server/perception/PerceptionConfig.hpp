#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "proto/FieldReader.hpp"
#include "vehicle/measure/DetectionRanger.hpp"
#include "vehicle/media/capture/CameraConfig.hpp"
#include "vehicle/perception/dnn/YoloConfig.hpp"
#include "vehicle/perception/preprocess/PreprocessConfig.hpp"

namespace scorpion::server::perception {

// The `perception` section, per camera id:
// {"front": {"detectors": ["markers"], "preprocess": {...}, "yolo": {...}}}.
struct CameraPerception {
  // The detectors that look at the pixels ("markers", "cracks"); not given: the default below.
  std::optional<std::vector<std::string>> detectors;
  vehicle::perception::preprocess::PreprocessConfig preprocess;
  std::optional<vehicle::perception::dnn::YoloConfig> yolo;  // none: the default (yolo_for)
  bool yolo_off = false;  // `"yolo": null`: no YOLO detector, not even the default one
};
using PerceptionConfig = std::map<std::string, CameraPerception>;

// The pixel detectors a camera runs, in order: its `detectors`, else markers and cracks on
// every camera but a test pattern.
std::vector<std::string> pixel_detectors_for(const vehicle::media::capture::CameraConfig& camera,
                                             const PerceptionConfig& cfg);

// The YOLO model a camera runs: its `yolo`; else the shipped model on the front camera (when it
// is not a test pattern), so the overlay comes from a network looking at the pixels; none when
// the camera says `"yolo": null`. model_dir: where the shipped model is (dnn::ShippedModel).
std::optional<vehicle::perception::dnn::YoloConfig> yolo_for(
    const vehicle::media::capture::CameraConfig& camera, const PerceptionConfig& cfg,
    const std::string& model_dir);

// The section from a config file (its cameras; `known_sizes_m` is read by the function below);
// throws std::runtime_error naming origin, the key and why.
PerceptionConfig perception_from_json(const nlohmann::json& section, const std::string& origin);

// `perception.known_sizes_m`: {"<class>": size in metres, ...}, the physical size detections of
// a class are ranged from (vehicle/measure/DetectionRanger); throws std::runtime_error naming
// origin and the key when a size is not a number within 0.005..50 m or a class name is empty.
vehicle::measure::KnownSizes known_sizes_from_json(const nlohmann::json& sizes,
                                                   const std::string& origin);
// The sizes in force: the configured ones, else the simulator's scene's (its markers' plates).
vehicle::measure::KnownSizes known_sizes_or_default(
    const std::optional<vehicle::measure::KnownSizes>& configured);
// Every class the cameras' detectors can name: the simulator's objects (synthetic cameras), the
// markers' and the cracks' classes, the test camera's ball, the YOLO models' names files.
// complete: false when a YOLO model's names file could not be read (its classes are unknown).
std::set<std::string> nameable_classes(
    const std::vector<vehicle::media::capture::CameraConfig>& cameras, const PerceptionConfig& cfg,
    const std::string& model_dir, bool& complete);
// Throws std::runtime_error naming `perception.known_sizes_m.<class>` when a configured class is
// not one the detectors can name (a typo would otherwise never range anything).
void check_known_sizes(const vehicle::measure::KnownSizes& sizes,
                       const std::vector<vehicle::media::capture::CameraConfig>& cameras,
                       const PerceptionConfig& cfg, const std::string& model_dir);
nlohmann::json perception_json(const PerceptionConfig& cfg);
std::string perception_keys_reference();

// One camera's pre-processing or model from JSON over `base` (keys not given keep their
// value); an unknown key, a wrong type or a value out of range is the error (which field).
std::optional<proto::FieldError> read_preprocess(
    const nlohmann::json& j, vehicle::perception::preprocess::PreprocessConfig& base);
std::optional<proto::FieldError> read_yolo(const nlohmann::json& j,
                                           vehicle::perception::dnn::YoloConfig& base);
nlohmann::json preprocess_json(const vehicle::perception::preprocess::PreprocessConfig& c);
nlohmann::json yolo_json(const vehicle::perception::dnn::YoloConfig& c);

}  // namespace scorpion::server::perception
