#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "vehicle/core/Clock.hpp"

namespace scorpion::server::recording {

// One CSV (or any line) file written on a thread of its own, for the logs that must never make
// their producers wait for the disk: push() queues text formatted on the caller's thread. A
// queue past its bound drops the rows and counts them, and says so through on_problem at most
// every drop_alert_interval_ns; what was accepted is written in order and fsynced about every
// sync_interval_ns and at close(), so after a crash the file is whole up to the last second.
class RowFileWriter {
 public:
  struct Options {
    std::string path;
    std::string header;                   // written first (the CSV's column names)
    std::string what = "log";             // how messages name it: "the detection log"
    std::string code = "log";             // alert codes: <code>_dropping, <code>_failed
    std::string disk = "the disk";        // what to check: "the recordings disk"
    std::size_t max_queued_rows = 20000;  // about 3 MB: seconds of every producer on a stall
    std::int64_t sync_interval_ns = 1'000'000'000;
    std::int64_t drop_alert_interval_ns = 5'000'000'000;
  };
  struct Stats {
    std::uint64_t rows_accepted = 0;
    std::uint64_t rows_written = 0;
    std::uint64_t rows_dropped = 0;
    std::uint64_t bytes_written = 0;
    bool failed = false;
  };
  // code: "<code>_dropping" (the queue is full), "<code>_failed" (a write failed; later rows
  // are dropped). Called from a producer's or the writer's own thread.
  using OnProblem = std::function<void(const std::string& code, const std::string& message)>;

  // Creates the file and writes the header; throws naming the path when it cannot.
  RowFileWriter(Options opt, const vehicle::core::Clock& clock, OnProblem on_problem);
  ~RowFileWriter();  // close()
  RowFileWriter(const RowFileWriter&) = delete;
  RowFileWriter& operator=(const RowFileWriter&) = delete;

  // Any thread: `rows` lines of text. False when they were dropped (queue full, failed, closed).
  bool push(std::string text, std::size_t rows);
  // Writes what was accepted, fsyncs, closes and joins the thread.
  void close();

  [[nodiscard]] Stats stats() const;
  [[nodiscard]] const std::string& path() const;

 private:
  struct State;
  static void run(const std::shared_ptr<State>& s);

  std::shared_ptr<State> state_;
  std::thread thread_;
};

}  // namespace scorpion::server::recording
