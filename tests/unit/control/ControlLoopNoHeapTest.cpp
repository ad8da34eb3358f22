// A program of its own: replaces the global operator new and counts every call while the
// control loop steps in station keeping (estimator, station keeper, allocation, simulator),
// in a gusty current with USBL fixes arriving, through a thruster failure and a mode change.
// The steady state must not allocate at all.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "vehicle/backend/SimBackend.hpp"
#include "vehicle/control/AllocationStage.hpp"
#include "vehicle/control/ControlLoop.hpp"
#include "vehicle/core/ManualClock.hpp"

// GCC sees free() on memory from the (replaced) operator new; here both ends are ours.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_news{0};

void* counted_alloc(std::size_t n, std::size_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_news.fetch_add(1, std::memory_order_relaxed);
  if (n == 0) n = 1;
  return align > alignof(std::max_align_t)
             ? std::aligned_alloc(align, (n + align - 1) / align * align)
             : std::malloc(n);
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

using namespace scorpion::vehicle;

TEST(ControlLoopNoHeap, StationKeepingStepsNeverAllocate) {
  core::ManualClock clock(1'000'000'000);
  sim::SimConfig cfg;
  cfg.initial_depth_m = 3;
  cfg.sensor_profile = "usbl";
  cfg.current_ned = {0.3, 0.1, 0};
  cfg.gust_sigma_m_s = 0.05;
  backend::SimBackend sim(cfg, clock);
  ASSERT_FALSE(sim.configure());
  control::AllocationStage stage(allocation::vectored_6dof_layout(), {});
  control::ControlLoop loop(control::ControlLoopConfig{}, clock, sim, stage);
  std::int64_t seq = 0;
  auto step = [&](double surge) {
    control::ControlCommand c;
    c.kind = control::ControlCommand::Kind::kInput;
    c.input.seq = ++seq;
    c.input.t_rx_mono_ns = clock.now_mono_ns();
    c.input.axis_count = 4;
    c.input.axes[3] = -surge;
    loop.submit(c);
    clock.advance_ns(5'000'000);
    loop.step();
  };
  auto command = [&](control::ControlCommand c) { loop.submit(c); };
  for (int i = 0; i < 100; ++i) step(0);
  control::ControlCommand c;
  c.kind = control::ControlCommand::Kind::kSetMode;
  c.mode = control::ControlMode::kStationKeep;
  command(c);
  c.kind = control::ControlCommand::Kind::kArm;
  command(c);
  for (int i = 0; i < 2000; ++i) step(0);  // warm-up: first-use paths may allocate
  control::ControlSnapshot snap;
  loop.snapshots().read(snap);
  ASSERT_EQ(snap.mode, control::ControlMode::kStationKeep);
  ASSERT_TRUE(snap.armed);

  g_counting = true;
  for (int i = 0; i < 6000; ++i) {
    step(i > 2000 && i < 2400 ? 0.5 : 0.0);  // the pilot nudges the setpoint
    if (i == 3000) sim.set_thruster_failed(1, true);
    if (i == 3200) {
      control::ControlCommand d;
      d.kind = control::ControlCommand::Kind::kSetThrusterEnabled;
      d.thruster = 1;
      d.enabled = false;
      command(d);
    }
    if (i == 4000) {
      control::ControlCommand m;
      m.kind = control::ControlCommand::Kind::kSetMode;
      m.mode = control::ControlMode::kDepthHold;
      command(m);
    }
    if (i == 4500) {
      control::ControlCommand m;
      m.kind = control::ControlCommand::Kind::kSetMode;
      m.mode = control::ControlMode::kStationKeep;
      command(m);
    }
  }
  g_counting = false;
  loop.snapshots().read(snap);
  EXPECT_EQ(snap.mode, control::ControlMode::kStationKeep);
  EXPECT_GT(loop.navigation().usbl_accepted, 50u);
  EXPECT_EQ(g_news.load(), 0) << "heap allocations in 6000 control steps";
}
