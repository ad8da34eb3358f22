#pragma once

#include <array>
#include <cstdint>

#include "vehicle/core/LatestValue.hpp"

namespace scorpion::vehicle::core {

// A bounded ring of events from one writer (the control loop) to many readers. The writer
// never waits; a reader keeps its own cursor and is told if it fell a whole ring behind.
template <typename T, std::size_t N>
class EventRing {
 public:
  // Returns the event's sequence number (1, 2, ...).
  std::uint64_t push(const T& e) {
    const std::uint64_t seq = head_.load(std::memory_order_relaxed) + 1;
    slots_[seq % N].value.publish(typename Slot::Stamped{seq, e});
    head_.store(seq, std::memory_order_release);
    return seq;
  }

  [[nodiscard]] std::uint64_t head() const { return head_.load(std::memory_order_acquire); }

  // Reads the event with sequence seq; false if it is not written yet or was overwritten.
  bool read(std::uint64_t seq, T& out) const {
    if (seq == 0 || seq > head()) return false;
    typename Slot::Stamped s{};
    if (!slots_[seq % N].value.read(s) || s.seq != seq) return false;
    out = s.event;
    return true;
  }

  static constexpr std::size_t capacity() { return N; }

 private:
  struct Slot {
    struct Stamped {
      std::uint64_t seq;
      T event;
    };
    LatestValue<Stamped> value;
  };
  std::array<Slot, N> slots_{};
  std::atomic<std::uint64_t> head_{0};
};

}  // namespace scorpion::vehicle::core
