#include "server/recording/DetectionLog.hpp"

#include "server/recording/DetectionCsv.hpp"

namespace scorpion::server::recording {

namespace {

RowFileWriter::Options writer_options(const DetectionLog::Options& o) {
  RowFileWriter::Options w;
  w.path = o.path;
  w.header = DetectionCsv::header();
  w.what = "the detection log";
  w.code = "detection_log";
  w.disk = "the recordings disk";
  w.max_queued_rows = o.max_queued_rows;
  w.sync_interval_ns = o.sync_interval_ns;
  w.drop_alert_interval_ns = o.drop_alert_interval_ns;
  return w;
}

}  // namespace

DetectionLog::DetectionLog(Options opt, const vehicle::core::Clock& clock, OnProblem on_problem)
    : writer_(writer_options(opt), clock, std::move(on_problem)) {}

bool DetectionLog::push(std::string_view camera, const vehicle::image::FrameInfo& frame,
                        const std::vector<vehicle::image::Detection>& detections) {
  if (detections.empty()) return true;
  std::string text;
  DetectionCsv::append_rows(text, camera, frame, detections);  // on the caller's thread
  return writer_.push(std::move(text), detections.size());
}

}  // namespace scorpion::server::recording
