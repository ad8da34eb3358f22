#pragma once

#include <cstdint>

namespace scorpion::server {

// A rate limit: `rate` tokens a second up to `burst` held, one taken per message. It starts
// full, so a client's first burst passes; a client sending faster than the rate runs dry and
// its extra messages are refused until the bucket refills. Pure: the caller passes the time.
class TokenBucket {
 public:
  TokenBucket(double rate_per_s, double burst) : rate_(rate_per_s), burst_(burst), tokens_(burst) {}

  // True (and a token taken) when a message at now_ns is within the limit.
  bool take(std::int64_t now_ns);
  // The tokens held at now_ns (refilled to then), for tests and status.
  [[nodiscard]] double tokens(std::int64_t now_ns) const;
  [[nodiscard]] double rate() const { return rate_; }
  [[nodiscard]] double burst() const { return burst_; }

 private:
  double rate_;
  double burst_;
  double tokens_;
  std::int64_t last_ns_ = 0;
  bool started_ = false;
};

}  // namespace scorpion::server
