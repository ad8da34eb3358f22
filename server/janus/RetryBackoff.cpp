#include "server/janus/RetryBackoff.hpp"

#include <algorithm>

namespace scorpion::server::janus {

std::int64_t RetryBackoff::failed(std::int64_t now_ns) {
  delay_ = delay_ == 0 ? first_ : std::min(delay_ * 2, max_);
  next_at_ = now_ns + delay_;
  return delay_;
}

}  // namespace scorpion::server::janus
