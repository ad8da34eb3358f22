#include "server/video/MeasureRequest.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace scorpion::server::video {

namespace {

using nlohmann::json;

constexpr double kMaxPx = 1e5;  // far beyond any picture: the measurer checks the real bounds

// [x, y] at field; false (with the error) when it is not two finite numbers.
bool read_point(const json& v, const std::string& field, Eigen::Vector2d& out,
                proto::FieldError& error) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    error = {"bad_type", field + " must be a point [x, y] in the picture's pixels", field};
    return false;
  }
  out = {v[0].get<double>(), v[1].get<double>()};
  if (!out.allFinite() || out.cwiseAbs().maxCoeff() > kMaxPx) {
    error = {"out_of_range", field + " must be finite pixel coordinates", field};
    return false;
  }
  return true;
}

// [[x, y], [x, y]] at field.
bool read_pair(const json& v, const std::string& field, vehicle::measure::PointPair& out,
               proto::FieldError& error) {
  if (!v.is_array() || v.size() != 2) {
    error = {"bad_type", field + " must be two points [[x, y], [x, y]]", field};
    return false;
  }
  return read_point(v[0], field + "[0]", out.first, error) &&
         read_point(v[1], field + "[1]", out.second, error);
}

}  // namespace

std::optional<MeasureRequest> MeasureRequest::parse(const std::string& body,
                                                    proto::FieldError& error) {
  const json j = json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = {"bad_json",
             "the body must be a JSON object {camera, ref: {points, length_m}, targets}", ""};
    return std::nullopt;
  }
  MeasureRequest r;
  proto::FieldReader f(j);
  f.string("camera", r.camera, true, 64);
  const json* ref = f.object("ref", true);
  const json* targets = f.array("targets", true, kMaxTargets);
  f.boolean("refine", r.refine, false);
  long long seq = 0;
  if (f.integer("frame_seq", seq, false, 1, std::numeric_limits<long long>::max()) && seq > 0) {
    r.frame_seq = static_cast<std::uint64_t>(seq);
  }
  if (!f.ok()) {
    error = *f.error();
    return std::nullopt;
  }
  proto::FieldReader rf(*ref, "ref");
  rf.number("length_m", r.reference_length_m, true, 1e-4, 1e3);
  const json* points = rf.array("points", true, 2);
  if (!rf.ok()) {
    error = *rf.error();
    return std::nullopt;
  }
  if (!read_pair(*points, "ref.points", r.reference, error)) return std::nullopt;
  // Judged on the clicks, before refinement: two clicks this close give no scale, whatever
  // the refiner later finds near them.
  if ((r.reference.first - r.reference.second).norm() < kMinReferencePx) {
    error = {"bad_value",
             "ref.points are under 5 px apart: click the two ends of the reference, farther apart",
             "ref.points"};
    return std::nullopt;
  }
  if (targets->empty()) {
    error = {"missing_field", "targets must hold at least one pair of points to measure",
             "targets"};
    return std::nullopt;
  }
  for (std::size_t i = 0; i < targets->size(); ++i) {
    vehicle::measure::PointPair p;
    if (!read_pair((*targets)[i], "targets[" + std::to_string(i) + "]", p, error)) {
      return std::nullopt;
    }
    r.targets.push_back(p);
  }
  return r;
}

}  // namespace scorpion::server::video
