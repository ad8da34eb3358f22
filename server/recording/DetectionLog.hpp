#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "server/recording/RowFileWriter.hpp"
#include "vehicle/core/Clock.hpp"
#include "vehicle/image/Detection.hpp"
#include "vehicle/image/FrameInfo.hpp"

namespace scorpion::server::recording {

// A dive's detection log: one CSV (DetectionCsv) written by a RowFileWriter on a thread of its
// own. Detector workers call push(), which formats the rows on their thread and queues them; it
// never waits for the disk. A queue past its bound drops the frame's rows and counts them, and
// says so through on_problem at most every drop_alert_interval_ns, so a slow disk costs rows
// that are counted and announced instead of detector frames. What was accepted is written in
// order and fsynced about every sync_interval_ns and at close().
class DetectionLog {
 public:
  struct Options {
    std::string path;
    std::size_t max_queued_rows = 20000;  // about 3 MB: seconds of every detector on a stall
    std::int64_t sync_interval_ns = 1'000'000'000;
    std::int64_t drop_alert_interval_ns = 5'000'000'000;
  };
  using Stats = RowFileWriter::Stats;
  // code: "detection_log_dropping" (the queue is full), "detection_log_failed" (a write failed;
  // later rows are dropped). Called from a worker's or the log's own thread.
  using OnProblem = RowFileWriter::OnProblem;

  // Creates the file and writes the header; throws naming the path when it cannot.
  DetectionLog(Options opt, const vehicle::core::Clock& clock, OnProblem on_problem);
  DetectionLog(const DetectionLog&) = delete;
  DetectionLog& operator=(const DetectionLog&) = delete;

  // Any thread. False when the rows were dropped (queue full, failed or closed).
  bool push(std::string_view camera, const vehicle::image::FrameInfo& frame,
            const std::vector<vehicle::image::Detection>& detections);
  // Writes what was accepted, fsyncs, closes and joins the thread.
  void close() { writer_.close(); }

  [[nodiscard]] Stats stats() const { return writer_.stats(); }
  [[nodiscard]] const std::string& path() const { return writer_.path(); }

 private:
  RowFileWriter writer_;  // closed by its destructor
};

}  // namespace scorpion::server::recording
