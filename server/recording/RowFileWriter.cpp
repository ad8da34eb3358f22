#include "server/recording/RowFileWriter.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>

namespace scorpion::server::recording {

struct RowFileWriter::State {
  struct Chunk {
    std::string text;
    std::size_t rows = 0;
  };

  Options opt;
  const vehicle::core::Clock& clock;
  OnProblem on_problem;
  int fd = -1;
  mutable std::mutex mutex;
  std::condition_variable cv;
  std::deque<Chunk> queue;
  std::size_t queued_rows = 0;
  bool closing = false;
  Stats stats;
  std::int64_t last_drop_alert_ns = 0;
  bool drop_alerted = false;

  State(Options o, const vehicle::core::Clock& c, OnProblem p)
      : opt(std::move(o)), clock(c), on_problem(std::move(p)) {}

  // Writes all of text; false with errno set when the file refuses it.
  bool write_all(const std::string& text) const {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }

  void sync() const {
    // A pipe or a terminal cannot be synced (EINVAL): nothing is lost by not doing it.
    while (::fsync(fd) != 0 && errno == EINTR) {
    }
  }
};

RowFileWriter::RowFileWriter(Options opt, const vehicle::core::Clock& clock, OnProblem on_problem)
    : state_(std::make_shared<State>(std::move(opt), clock, std::move(on_problem))) {
  auto& s = *state_;
  s.fd = ::open(s.opt.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (s.fd < 0 || !s.write_all(s.opt.header)) {
    const std::string why = std::strerror(errno);
    if (s.fd >= 0) ::close(s.fd);
    throw std::runtime_error(s.opt.what + " '" + s.opt.path + "' cannot be written: " + why +
                             "; check that its folder is writable and not full");
  }
  s.stats.bytes_written = s.opt.header.size();
  thread_ = std::thread([st = state_] { run(st); });
}

RowFileWriter::~RowFileWriter() {
  close();
}

const std::string& RowFileWriter::path() const {
  return state_->opt.path;
}

bool RowFileWriter::push(std::string text, std::size_t rows) {
  if (rows == 0) return true;
  auto& s = *state_;
  State::Chunk chunk{std::move(text), rows};
  std::string alert;
  {
    const std::lock_guard lock(s.mutex);
    const bool room = s.queued_rows + chunk.rows <= s.opt.max_queued_rows;
    if (room && !s.closing && !s.stats.failed) {
      s.queued_rows += chunk.rows;
      s.stats.rows_accepted += chunk.rows;
      s.queue.push_back(std::move(chunk));
      s.cv.notify_one();
      return true;
    }
    s.stats.rows_dropped += chunk.rows;
    const auto now = s.clock.now_mono_ns();
    if (!room && !s.stats.failed &&
        (!s.drop_alerted || now - s.last_drop_alert_ns >= s.opt.drop_alert_interval_ns)) {
      s.drop_alerted = true;
      s.last_drop_alert_ns = now;
      alert = s.opt.what + " '" + s.opt.path + "' has dropped " +
              std::to_string(s.stats.rows_dropped) + " rows: " + std::to_string(s.queued_rows) +
              " rows are waiting for the disk; check " + s.opt.disk;
    }
  }
  if (!alert.empty() && s.on_problem) s.on_problem(s.opt.code + "_dropping", alert);
  return false;
}

void RowFileWriter::run(const std::shared_ptr<State>& st) {
  auto& s = *st;
  std::int64_t last_sync_ns = s.clock.now_mono_ns();
  bool unsynced = false;
  std::unique_lock lock(s.mutex);
  for (;;) {
    if (s.queue.empty() && !s.closing) {
      if (unsynced) {
        // Idle with rows not yet on the disk: sync them after the interval, not per frame.
        s.cv.wait_for(lock, std::chrono::nanoseconds(s.opt.sync_interval_ns));
      } else {
        s.cv.wait(lock);
      }
    }
    std::deque<State::Chunk> batch;
    batch.swap(s.queue);
    s.queued_rows = 0;
    const bool closing = s.closing;
    lock.unlock();
    std::size_t rows = 0;
    std::uint64_t bytes = 0;
    std::string error;
    for (const auto& c : batch) {
      if (!s.write_all(c.text)) {
        error = std::strerror(errno);
        break;
      }
      rows += c.rows;
      bytes += c.text.size();
    }
    unsynced = unsynced || rows > 0;
    const auto now = s.clock.now_mono_ns();
    if (unsynced && (closing || batch.empty() || now - last_sync_ns >= s.opt.sync_interval_ns)) {
      s.sync();
      last_sync_ns = now;
      unsynced = false;
    }
    lock.lock();
    s.stats.rows_written += rows;
    s.stats.bytes_written += bytes;
    if (!error.empty() && !s.stats.failed) {
      s.stats.failed = true;
      std::uint64_t lost = 0;
      for (const auto& c : batch) lost += c.rows;
      s.stats.rows_dropped += lost - rows;
      lock.unlock();
      if (s.on_problem) {
        s.on_problem(s.opt.code + "_failed",
                     s.opt.what + " '" + s.opt.path + "' cannot be written (" + error +
                         "); later rows are not logged: check " + s.opt.disk);
      }
      lock.lock();
    }
    if (closing && s.queue.empty()) return;
  }
}

void RowFileWriter::close() {
  {
    const std::lock_guard lock(state_->mutex);
    if (state_->closing) return;
    state_->closing = true;
  }
  state_->cv.notify_all();
  if (thread_.joinable()) thread_.join();
  state_->sync();
  ::close(state_->fd);
}

RowFileWriter::Stats RowFileWriter::stats() const {
  const std::lock_guard lock(state_->mutex);
  return state_->stats;
}

}  // namespace scorpion::server::recording
