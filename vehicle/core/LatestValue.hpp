#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace scorpion::vehicle::core {

// One writer, many readers, newest value wins; the writer never waits for a reader.
// A triple buffer would serve one reader; a seqlock serves many, so this is a seqlock
// over a trivially-copyable T (readers retry if the writer moved under them).
template <typename T>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<T>, "LatestValue needs a plain struct");

 public:
  void publish(const T& value) {
    const std::uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    copy_in(value);
    std::atomic_thread_fence(std::memory_order_release);
    seq_.store(s + 2, std::memory_order_release);
  }

  // Returns false when nothing has been published yet.
  bool read(T& out, std::uint64_t* version = nullptr) const {
    for (;;) {
      const std::uint64_t s1 = seq_.load(std::memory_order_acquire);
      if (s1 == 0) return false;
      if (s1 & 1U) continue;
      copy_out(out);
      std::atomic_thread_fence(std::memory_order_acquire);
      const std::uint64_t s2 = seq_.load(std::memory_order_relaxed);
      if (s1 == s2) {
        if (version != nullptr) *version = s1 / 2;
        return true;
      }
    }
  }

  [[nodiscard]] std::uint64_t version() const { return seq_.load(std::memory_order_acquire) / 2; }

 private:
  // Word-wise relaxed atomic copies keep the race between writer and reader defined.
  static constexpr std::size_t kWords =
      (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);

  void copy_in(const T& value) {
    std::array<std::uint64_t, kWords> tmp{};
    std::memcpy(tmp.data(), &value, sizeof(T));
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(tmp[i], std::memory_order_relaxed);
  }
  void copy_out(T& out) const {
    std::array<std::uint64_t, kWords> tmp{};
    for (std::size_t i = 0; i < kWords; ++i) tmp[i] = words_[i].load(std::memory_order_relaxed);
    std::memcpy(static_cast<void*>(&out), tmp.data(), sizeof(T));
  }

  std::atomic<std::uint64_t> seq_{0};
  std::array<std::atomic<std::uint64_t>, kWords> words_{};
};

}  // namespace scorpion::vehicle::core
