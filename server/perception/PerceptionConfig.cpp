#include "server/perception/PerceptionConfig.hpp"

#include <stdexcept>

#include "vehicle/perception/dnn/ClassNames.hpp"
#include "vehicle/perception/dnn/ShippedModel.hpp"
#include "vehicle/perception/markers/MarkerDetector.hpp"
#include "vehicle/sim/render/Scene.hpp"

namespace scorpion::server::perception {

namespace {

using nlohmann::json;
namespace pre = vehicle::perception::preprocess;
namespace dnn = vehicle::perception::dnn;

// The first key of j that is not among the allowed ones, as an error.
std::optional<proto::FieldError> unknown_key(const json& j, std::initializer_list<const char*> keys,
                                             const std::string& where) {
  if (!j.is_object()) return proto::FieldError{"bad_type", where + " must be an object", where};
  for (const auto& [k, v] : j.items()) {
    bool known = false;
    for (const char* a : keys) known = known || k == a;
    if (!known) {
      std::string list;
      for (const char* a : keys) list += (list.empty() ? "" : ", ") + std::string(a);
      return proto::FieldError{"unknown_field", where + ": unknown key '" + k + "'; known: " + list,
                               k};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<proto::FieldError> read_preprocess(const json& j, pre::PreprocessConfig& base) {
  if (auto e = unknown_key(j,
                           {"white_balance", "wb_clip_percent", "wb_max_gain", "clahe",
                            "clahe_clip_limit", "clahe_tiles"},
                           "preprocess")) {
    return e;
  }
  pre::PreprocessConfig c = base;
  proto::FieldReader r(j);
  long long tiles = c.clahe_tiles;
  r.boolean("white_balance", c.white_balance, false);
  r.number("wb_clip_percent", c.wb_clip_percent, false, 0, 20);
  r.number("wb_max_gain", c.wb_max_gain, false, 1, 10);
  r.boolean("clahe", c.clahe, false);
  r.number("clahe_clip_limit", c.clahe_clip_limit, false, 0.5, 40);
  r.integer("clahe_tiles", tiles, false, 1, 32);
  if (!r.ok()) return r.error();
  c.clahe_tiles = static_cast<int>(tiles);
  base = c;
  return std::nullopt;
}

std::optional<proto::FieldError> read_yolo(const json& j, dnn::YoloConfig& base) {
  if (auto e = unknown_key(
          j,
          {"model", "classes", "layout", "input_width", "input_height", "rgb", "scale", "centred",
           "pad_value", "score_threshold", "class_thresholds", "iou_threshold", "max_detections"},
          "yolo")) {
    return e;
  }
  dnn::YoloConfig c = base;
  proto::FieldReader r(j);
  std::string layout(dnn::to_string(c.layout));
  long long w = c.input_width, h = c.input_height, max = c.max_detections;
  double score = c.score_threshold, iou = c.iou_threshold;
  r.string("model", c.model, false, 4096);
  r.string("classes", c.classes, false, 4096);
  r.string("layout", layout, false);
  r.integer("input_width", w, false, 32, 4096);
  r.integer("input_height", h, false, 32, 4096);
  r.number("score_threshold", score, false, 0, 1);
  r.number("iou_threshold", iou, false, 0.01, 1);
  r.integer("max_detections", max, false, 1, 10000);
  // The conventions are optional: absent = the layout's default.
  bool flag = false;
  if (j.contains("rgb") && r.boolean("rgb", flag, true)) c.rgb = flag;
  if (j.contains("centred") && r.boolean("centred", flag, true)) c.centred = flag;
  double scale = 0;
  if (j.contains("scale") && r.number("scale", scale, true, 1e-6, 1)) c.scale = scale;
  long long pad = 0;
  if (j.contains("pad_value") && r.integer("pad_value", pad, true, 0, 255)) {
    c.pad_value = static_cast<int>(pad);
  }
  if (const auto* t = r.object("class_thresholds", false)) {
    c.class_thresholds.clear();
    for (const auto& [name, v] : t->items()) {
      if (!v.is_number() || v.get<double>() < 0 || v.get<double>() > 1) {
        return proto::FieldError{"out_of_range", "class_thresholds." + name + " must be 0-1",
                                 "class_thresholds." + name};
      }
      c.class_thresholds[name] = v.get<float>();
    }
  }
  if (!r.ok()) return r.error();
  if (!dnn::parse_layout(layout, c.layout)) {
    return proto::FieldError{"out_of_range",
                             "layout '" + layout + "': allowed auto, ultralytics, yolov5, yolox",
                             "layout"};
  }
  c.input_width = static_cast<int>(w);
  c.input_height = static_cast<int>(h);
  c.score_threshold = static_cast<float>(score);
  c.iou_threshold = static_cast<float>(iou);
  c.max_detections = static_cast<int>(max);
  if (auto why = c.validate(); !why.empty()) {
    return proto::FieldError{"out_of_range", "yolo: " + why,
                             why.substr(0, why.find_first_of(" :"))};
  }
  base = c;
  return std::nullopt;
}

json preprocess_json(const pre::PreprocessConfig& c) {
  return {{"white_balance", c.white_balance},       {"wb_clip_percent", c.wb_clip_percent},
          {"wb_max_gain", c.wb_max_gain},           {"clahe", c.clahe},
          {"clahe_clip_limit", c.clahe_clip_limit}, {"clahe_tiles", c.clahe_tiles}};
}

json yolo_json(const dnn::YoloConfig& c) {
  json j = {{"model", c.model},
            {"classes", c.classes},
            {"layout", std::string(dnn::to_string(c.layout))},
            {"input_width", c.input_width},
            {"input_height", c.input_height},
            {"score_threshold", c.score_threshold},
            {"class_thresholds", c.class_thresholds},
            {"iou_threshold", c.iou_threshold},
            {"max_detections", c.max_detections}};
  if (c.rgb) j["rgb"] = *c.rgb;
  if (c.scale) j["scale"] = *c.scale;
  if (c.centred) j["centred"] = *c.centred;
  if (c.pad_value) j["pad_value"] = *c.pad_value;
  return j;
}

PerceptionConfig perception_from_json(const json& section, const std::string& origin) {
  auto fail = [&](const std::string& key, const std::string& why) {
    throw std::runtime_error(origin + ": key 'perception." + key + "': " + why);
  };
  if (!section.is_object()) fail("", "must be an object of cameras by id");
  PerceptionConfig out;
  for (const auto& [camera, body] : section.items()) {
    if (camera == "known_sizes_m") continue;  // not a camera: known_sizes_from_json
    if (auto e = unknown_key(body, {"detectors", "preprocess", "yolo"}, camera)) {
      fail(camera, e->message);
    }
    CameraPerception cp;
    if (body.contains("detectors")) {
      const auto& list = body["detectors"];
      if (!list.is_array()) fail(camera + ".detectors", "must be an array of names");
      cp.detectors.emplace();
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string at = camera + ".detectors[" + std::to_string(i) + "]";
        if (!list[i].is_string()) fail(at, "must be a string");
        const auto name = list[i].get<std::string>();
        if (name != "markers" && name != "cracks") {
          fail(at, "unknown detector '" + name + "' (known: markers, cracks)");
        }
        cp.detectors->push_back(name);
      }
    }
    if (body.contains("preprocess")) {
      if (auto e = read_preprocess(body["preprocess"], cp.preprocess)) {
        fail(camera + ".preprocess." + e->field, e->message);
      }
    }
    if (body.contains("yolo") && body["yolo"].is_null()) {
      cp.yolo_off = true;
    } else if (body.contains("yolo")) {
      dnn::YoloConfig y;
      if (auto e = read_yolo(body["yolo"], y)) fail(camera + ".yolo." + e->field, e->message);
      if (y.model.empty()) fail(camera + ".yolo.model", "give the .onnx file");
      cp.yolo = y;
    }
    out[camera] = cp;
  }
  return out;
}

vehicle::measure::KnownSizes known_sizes_from_json(const json& sizes, const std::string& origin) {
  auto fail = [&](const std::string& key, const std::string& why) {
    throw std::runtime_error(origin + ": key 'perception.known_sizes_m" + key + "': " + why);
  };
  if (!sizes.is_object()) {
    fail("", "must be an object of sizes in metres by class, e.g. {\"marker_red_T\": 0.5}");
  }
  vehicle::measure::KnownSizes out;
  for (const auto& [cls, v] : sizes.items()) {
    if (cls.empty()) fail("", "a class name is empty");
    if (!v.is_number()) fail("." + cls, "must be a number of metres, got " + v.dump());
    const double m = v.get<double>();
    if (!(m >= 0.005 && m <= 50)) {
      fail("." + cls, "size " + v.dump() + " m must be within 0.005..50 m (the object's side)");
    }
    out[cls] = m;
  }
  return out;
}

vehicle::measure::KnownSizes known_sizes_or_default(
    const std::optional<vehicle::measure::KnownSizes>& configured) {
  if (configured) return *configured;
  return vehicle::sim::render::Scene::default_scene().known_sizes();
}

std::set<std::string> nameable_classes(
    const std::vector<vehicle::media::capture::CameraConfig>& cameras, const PerceptionConfig& cfg,
    const std::string& model_dir, bool& complete) {
  using vehicle::media::capture::CameraKind;
  complete = true;
  std::set<std::string> out;
  for (const auto& camera : cameras) {
    if (camera.kind == CameraKind::kSynthetic) {
      for (const auto& c : vehicle::sim::render::Scene::default_scene().classes()) out.insert(c);
    }
    if (camera.kind == CameraKind::kTest && camera.pattern == "ball") out.insert("ball");
    for (const auto& name : pixel_detectors_for(camera, cfg)) {
      if (name == "cracks") out.insert("crack");
      if (name != "markers") continue;
      for (const auto& colour : vehicle::perception::markers::MarkerDetector::default_colours()) {
        namespace mk = vehicle::perception::markers;
        for (const auto shape :
             {mk::MarkerShape::kT, mk::MarkerShape::kSquare, mk::MarkerShape::kCircle}) {
          out.insert("marker_" + colour.name + "_" + std::string(mk::shape_name(shape)));
        }
      }
    }
    if (const auto yolo = yolo_for(camera, cfg, model_dir)) {
      std::vector<std::string> names;
      std::string why;
      if (dnn::ClassNames::load(yolo->classes, names, why)) {
        out.insert(names.begin(), names.end());
      } else {
        complete = false;
      }
    }
  }
  return out;
}

void check_known_sizes(const vehicle::measure::KnownSizes& sizes,
                       const std::vector<vehicle::media::capture::CameraConfig>& cameras,
                       const PerceptionConfig& cfg, const std::string& model_dir) {
  bool complete = true;
  const auto classes = nameable_classes(cameras, cfg, model_dir, complete);
  if (!complete) return;  // a model's names are not known: its own load reports why
  for (const auto& [cls, size] : sizes) {
    if (classes.count(cls) != 0) continue;
    std::string list;
    for (const auto& c : classes) list += (list.empty() ? "" : ", ") + c;
    throw std::runtime_error("key 'perception.known_sizes_m." + cls + "': no detector of this " +
                             "server names class '" + cls + "' (they name: " + list +
                             "); correct the class or remove it");
  }
}

std::vector<std::string> pixel_detectors_for(const vehicle::media::capture::CameraConfig& camera,
                                             const PerceptionConfig& cfg) {
  if (const auto it = cfg.find(camera.id); it != cfg.end() && it->second.detectors) {
    return *it->second.detectors;
  }
  if (camera.kind == vehicle::media::capture::CameraKind::kTest) return {};
  return {"markers", "cracks"};
}

std::optional<dnn::YoloConfig> yolo_for(const vehicle::media::capture::CameraConfig& camera,
                                        const PerceptionConfig& cfg, const std::string& model_dir) {
  const auto it = cfg.find(camera.id);
  if (it != cfg.end() && it->second.yolo_off) return std::nullopt;
  if (it != cfg.end() && it->second.yolo) return it->second.yolo;
  if (camera.id != "front" || camera.kind == vehicle::media::capture::CameraKind::kTest) {
    return std::nullopt;
  }
  return dnn::ShippedModel::config(model_dir);
}

json perception_json(const PerceptionConfig& cfg) {
  json j = json::object();
  for (const auto& [camera, cp] : cfg) {
    if (cp.detectors) j[camera]["detectors"] = *cp.detectors;
    j[camera]["preprocess"] = preprocess_json(cp.preprocess);
    if (cp.yolo) j[camera]["yolo"] = yolo_json(*cp.yolo);
    if (cp.yolo_off) j[camera]["yolo"] = nullptr;
  }
  return j;
}

std::string perception_keys_reference() {
  return "  perception.<camera> (object, default none): what the camera's detectors see and run\n"
         "      detectors: the pixel detectors, [\"markers\", \"cracks\"] (default: both on every\n"
         "        camera but test patterns)\n"
         "      preprocess: white_balance (bool), wb_clip_percent (0-20, 1), wb_max_gain (1-10, "
         "4),\n"
         "        clahe (bool), clahe_clip_limit (0.5-40, 2), clahe_tiles (1-32, 8); live: PUT\n"
         "        /api/v1/perception/<camera>/preprocess\n"
         "      yolo: model (.onnx), classes (names file), layout (auto, ultralytics, yolov5, "
         "yolox),\n"
         "        input_width/input_height (640), rgb, scale, centred, pad_value (default by "
         "layout),\n"
         "        score_threshold (0.25), class_thresholds {name: t}, iou_threshold (0.45),\n"
         "        max_detections (100); live: PUT /api/v1/perception/<camera>/yolo; null: none.\n"
         "        Default on the front camera: Scorpion's own model "
         "(data/models/scorpion-objects)\n"
         "  perception.known_sizes_m (object, default the simulator's markers): {\"<class>\": m}\n"
         "      the physical size (a plate's side, a circle's diameter) every detection of the\n"
         "      class is ranged from (distance_m, distance_sigma_m); {}: none\n";
}

}  // namespace scorpion::server::perception
