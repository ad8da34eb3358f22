#include "server/TokenBucket.hpp"

#include <algorithm>

namespace scorpion::server {

double TokenBucket::tokens(std::int64_t now_ns) const {
  if (!started_) return burst_;
  // A clock that went back (never the steady clock) refills nothing rather than going negative.
  const double dt = static_cast<double>(std::max<std::int64_t>(0, now_ns - last_ns_)) * 1e-9;
  return std::min(burst_, tokens_ + dt * rate_);
}

bool TokenBucket::take(std::int64_t now_ns) {
  tokens_ = tokens(now_ns);
  if (!started_ || now_ns > last_ns_) last_ns_ = now_ns;
  started_ = true;
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

}  // namespace scorpion::server
