// How long one login's password check takes with PasswordHasher's default costs, and with a
// few others for comparison: the figure behind the default (docs/benchmarks.md). CPU time is
// printed beside wall time: on a shared machine the wall time counts the other processes too.
//   build/release/tests/bench/server/auth/bench_password_hash [repeats]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "server/auth/PasswordHasher.hpp"

using scorpion::server::auth::PasswordHasher;

namespace {
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double median_cpu_ms = 0;  // of the last median_verify_ms call

double median_verify_ms(const PasswordHasher::Cost& cost, int repeats) {
  const PasswordHasher h(cost);
  const auto stored = h.hash("a-long-password");
  std::vector<double> ms, cpu;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_ms();
    if (!PasswordHasher::verify(stored, "a-long-password")) std::abort();
    cpu.push_back(cpu_ms() - c0);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  median_cpu_ms = cpu[cpu.size() / 2];
  return ms[ms.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  const PasswordHasher::Cost def{};
  const double def_ms = median_verify_ms(def, repeats);
  std::printf(
      "default cost (t=%llu, m=%zu MiB): median verify %.1f ms wall, %.1f ms CPU, over %d\n",
      def.ops, def.mem_bytes >> 20, def_ms, median_cpu_ms, repeats);
  for (const PasswordHasher::Cost c :
       {PasswordHasher::Cost{2, 64u << 20}, PasswordHasher::Cost{3, 64u << 20},
        PasswordHasher::Cost{1, 16u << 20}}) {
    const double wall = median_verify_ms(c, repeats);
    std::printf("t=%llu, m=%zu MiB: median verify %.1f ms wall, %.1f ms CPU\n", c.ops,
                c.mem_bytes >> 20, wall, median_cpu_ms);
  }
  return 0;
}
