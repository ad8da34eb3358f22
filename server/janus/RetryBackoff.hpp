#pragma once

#include <cstdint>

namespace scorpion::server::janus {

// When to try an unreachable server again: first after `first`, then doubling up to `max`,
// back to `first` once it answered. Pure (times in ns from an injected clock).
class RetryBackoff {
 public:
  RetryBackoff(std::int64_t first_ns, std::int64_t max_ns) : first_(first_ns), max_(max_ns) {}
  // A failure at now: the delay until the next try (and that try's time, next_at()).
  std::int64_t failed(std::int64_t now_ns);
  void succeeded() { delay_ = 0; }
  [[nodiscard]] bool due(std::int64_t now_ns) const { return now_ns >= next_at_; }
  [[nodiscard]] std::int64_t next_at() const { return next_at_; }

 private:
  std::int64_t first_;
  std::int64_t max_;
  std::int64_t delay_ = 0;
  std::int64_t next_at_ = 0;
};

}  // namespace scorpion::server::janus
