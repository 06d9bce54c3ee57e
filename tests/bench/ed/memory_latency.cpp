// SPDX-License-Identifier: MIT
// Latency of one dependent load against the size of the memory it falls in: a pointer chase
// through one random cycle over every cache line of a buffer, so that each load waits for the
// last and no prefetcher can guess the next. With 4 kB pages and with 2 MB pages (transparent
// huge pages, asked for by madvise), the difference being the cost of the page walks.
//
// Why: above a few 10^4 spheres the event-driven engine's data no longer fit in cache, and each
// event waits on a chain of dependent loads (its particles, their cells, the candidates in those
// cells). This says what one link of that chain costs on the machine at hand.
//   memory_latency [--max-mb 128] [--loads 20000000]
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr std::size_t kLine = 64, kHuge = std::size_t{2} << 20;
volatile std::size_t sink;  // where the chase ends: kept, so the loads are too

// Nanoseconds per load of a chase through `bytes`, in pages of 2 MB if `huge`.
double chase(std::size_t bytes, bool huge, std::size_t loads) {
  // aligned_alloc wants a whole number of alignments; the chase uses the first `bytes` of it.
  const std::size_t allocated = (bytes + kHuge - 1) / kHuge * kHuge;
  void* memory = std::aligned_alloc(kHuge, allocated);
  if (!memory) {
    std::fprintf(stderr, "memory_latency: cannot allocate %zu bytes\n", allocated);
    std::exit(1);
  }
  madvise(memory, allocated, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
  auto* next = static_cast<std::size_t*>(memory);
  const std::size_t lines = bytes / kLine, stride = kLine / sizeof(std::size_t);
  std::vector<std::size_t> order(lines);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(1));
  for (std::size_t k = 0; k < lines; ++k) next[order[k] * stride] = order[(k + 1) % lines] * stride;
  std::size_t at = 0;
  for (std::size_t k = 0; k < lines; ++k) at = next[at];  // one lap first: the timed ones start warm
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < loads; ++k) at = next[at];
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  std::free(memory);
  sink = at;
  return ns / static_cast<double>(loads);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t max_mb = 128, loads = 20'000'000;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--max-mb")) max_mb = std::stoul(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--loads")) loads = std::stoul(argv[a + 1]);
    else {
      std::fprintf(stderr, "memory_latency: unknown option %s\n", argv[a]);
      return 2;
    }
  }
  std::printf("%8s %14s %14s\n", "MB", "ns_4kB_pages", "ns_2MB_pages");
  for (std::size_t mb = 1; mb <= max_mb; mb *= 2) {
    const std::size_t bytes = mb << 20;
    std::printf("%8zu %14.1f %14.1f\n", mb, chase(bytes, false, loads), chase(bytes, true, loads));
    std::fflush(stdout);
  }
  return 0;
}
