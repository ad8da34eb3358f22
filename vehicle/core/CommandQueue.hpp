#pragma once

#include <array>
#include <cstddef>
#include <mutex>

namespace scorpion::vehicle::core {

// Bounded queue from the network threads to the control loop. Producers hold the lock for
// one copy; the control loop only ever try-locks, so it never waits: a cycle that finds the
// lock taken simply takes the commands on the next cycle.
template <typename T, std::size_t N>
class CommandQueue {
 public:
  // False when the queue is full (the caller answers "busy").
  bool push(const T& item) {
    std::lock_guard lock(mutex_);
    if (count_ == N) return false;
    items_[(head_ + count_) % N] = item;
    ++count_;
    return true;
  }

  // Hands every queued item to f in order; returns how many, or 0 if the lock was busy.
  template <typename F>
  std::size_t try_drain(F&& f) {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return 0;
    const std::size_t n = count_;
    for (std::size_t i = 0; i < n; ++i) {
      f(items_[head_]);
      head_ = (head_ + 1) % N;
    }
    count_ = 0;
    return n;
  }

 private:
  std::mutex mutex_;
  std::array<T, N> items_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

}  // namespace scorpion::vehicle::core
