// Counts every call of the global operator new while allocate() runs. The replacement
// operators below serve the whole test program; they count only while counting is on.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>

#include "vehicle/allocation/AllocationSetup.hpp"
#include "vehicle/allocation/BvlsAllocator.hpp"
#include "vehicle/allocation/GroupScalingAllocator.hpp"
#include "vehicle/allocation/PseudoInverseAllocator.hpp"

// GCC sees free() on memory from the (replaced) operator new; here both ends are ours.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_news{0};

void* counted_alloc(std::size_t n, std::size_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_news.fetch_add(1, std::memory_order_relaxed);
  if (n == 0) n = 1;
  void* p = align > alignof(std::max_align_t)
                ? std::aligned_alloc(align, (n + align - 1) / align * align)
                : std::malloc(n);
  return p;
}
}  // namespace

void* operator new(std::size_t n) {
  if (void* p = counted_alloc(n, 0)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = counted_alloc(n, 0)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = counted_alloc(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = counted_alloc(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return counted_alloc(n, 0);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return counted_alloc(n, 0);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace scorpion::vehicle::allocation {
namespace {

class CountNews {
 public:
  CountNews() {
    g_news = 0;
    g_counting = true;
  }
  ~CountNews() { g_counting = false; }
  long count() const { return g_news.load(); }
};

TEST(AllocatorNoHeap, TheCounterSeesAnAllocation) {
  long seen = 0;
  {
    CountNews c;
    auto p = std::make_unique<int>(1);
    seen = c.count();
    EXPECT_EQ(*p, 1);
  }
  EXPECT_EQ(seen, 1);
}

TEST(AllocatorNoHeap, AllocateNeverCallsOperatorNew) {
  AllocationSetup s = AllocationSetup::make(vectored_6dof_layout(), 12.0, 90.0);
  BvlsAllocator bvls(s.b, s.mapper, s.limits);
  PseudoInverseAllocator pinv(s.b, s.mapper, s.limits);
  GroupScalingAllocator group(s.b, s.mapper, s.limits);
  GroupScalingAllocator ardusub(s.b, s.mapper, s.limits,
                                GroupScalingAllocator::OutputModel::kLinearPwm);
  Allocator* all[] = {&bvls, &pinv, &group, &ardusub};

  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Wrench cap = s.limits.axis_capacity(s.b);
  std::vector<Wrench> demands(500);
  for (auto& d : demands) {
    for (int j = 0; j < 6; ++j) d(j) = 1.5 * cap(j) * u(rng);
  }
  AllocationLimits off = s.limits;
  off.disable(5);

  double checksum = 0;
  long news = 0;
  {
    CountNews c;
    for (Allocator* a : all) {
      AllocationResult last = a->allocate(demands[0], s.limits);
      for (std::size_t k = 0; k < demands.size(); ++k) {
        const AllocationLimits lim =
            (k % 3 == 0 ? off : s.limits).slewed(last.command_n, 2000.0, 0.0025);
        last = a->allocate(demands[k], lim);
        checksum += last.total_current_a;
      }
    }
    news = c.count();
  }
  EXPECT_EQ(news, 0);
  EXPECT_GT(checksum, 0.0);
}

}  // namespace
}  // namespace scorpion::vehicle::allocation
