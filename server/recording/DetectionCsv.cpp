#include "server/recording/DetectionCsv.hpp"

#include "server/recording/CsvText.hpp"

namespace scorpion::server::recording {

namespace {

using vehicle::image::Detection;

void append_number(std::string& out, float v, int decimals) {
  CsvText::number(out, v, decimals);
}

template <typename Int>
void append_int(std::string& out, Int v) {
  CsvText::integer(out, v);
}

void append_points(std::string& out, const std::vector<Detection::Point>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out += ' ';
    append_number(out, points[i][0], 1);
    out += ':';
    append_number(out, points[i][1], 1);
  }
}

}  // namespace

std::string DetectionCsv::header() {
  return "t_utc_us,t_mono_ns,camera,seq,detector,class,score,x0_px,y0_px,x1_px,y1_px,track_id,"
         "object_id,distance_m,distance_sigma_m,keypoints_px,polyline_px,endpoints_px\n";
}

void DetectionCsv::append_field(std::string& out, std::string_view text) {
  CsvText::field(out, text);
}

void DetectionCsv::append_rows(std::string& out, std::string_view camera,
                               const vehicle::image::FrameInfo& frame,
                               const std::vector<Detection>& detections) {
  for (const auto& d : detections) {
    append_int(out, frame.t_capture_utc_us);
    out += ',';
    append_int(out, frame.t_capture_mono_ns);
    out += ',';
    append_field(out, camera);
    out += ',';
    append_int(out, frame.seq);
    out += ',';
    append_field(out, d.detector);
    out += ',';
    append_field(out, d.cls);
    out += ',';
    append_number(out, d.score, 4);
    for (const float v : d.bbox_px) {
      out += ',';
      append_number(out, v, 1);
    }
    out += ',';
    append_int(out, d.track_id);
    out += ',';
    append_int(out, d.id);
    out += ',';
    append_number(out, d.distance_m, 3);
    out += ',';
    append_number(out, d.distance_sigma_m, 3);
    out += ',';
    append_points(out, d.keypoints);
    out += ',';
    append_points(out, d.polyline);
    out += ',';
    if (d.endpoints_px) {
      const auto& e = *d.endpoints_px;
      append_points(out, {{e[0], e[1]}, {e[2], e[3]}});
    }
    out += '\n';
  }
}

}  // namespace scorpion::server::recording
