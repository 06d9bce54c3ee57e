// SPDX-License-Identifier: MIT
// Collisions per second of the event-driven engine against N and φ, sheared (γ̇ = 1), e_n = 0.8,
// e_t = 1, with the production measurements attached (collision statistics and one snapshot per N
// collisions), after a short equilibration. One line per (N, φ), with rates per wall second and per
// CPU second of this process (the second is the one to compare on a shared machine); with --repeat k
// the timed part is k segments of per-particle collisions each, and the line gives the median and
// the best segment (on a machine shared with other jobs the best is the steadier of the two).
// The real sweep is run by hand:
//   ed_bench [--n 500,4000,32000,100000] [--phi 0.3,0.5,0.55,0.58] [--per-particle 100] [--repeat 1]
// Instruction counts, repeatable on a loaded machine, come from callgrind with only the timed part
// instrumented (one (N, φ) per run; divide the total Ir by the collisions printed):
//   valgrind --tool=callgrind --instr-atstart=no ed_bench --n 4000 --phi 0.5 --per-particle 20
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bagnold/core/particles.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/measurements.hpp"
#include "bagnold/ed/packing.hpp"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

using namespace bagnold;
using namespace bagnold::ed;

namespace {

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) v.push_back(std::stod(item));
  return v;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> sizes{500, 4000, 32000, 100000}, fractions{0.3, 0.5, 0.55, 0.58};
  double per_particle = 100.0;
  int repeat = 1;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--n") sizes = parse_list(argv[a + 1]);
    else if (key == "--phi") fractions = parse_list(argv[a + 1]);
    else if (key == "--per-particle") per_particle = std::stod(argv[a + 1]);
    else if (key == "--repeat") repeat = std::stoi(argv[a + 1]);
    else {
      std::fprintf(stderr, "ed_bench: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  std::printf("%8s %6s %8s %11s %8s %8s %13s %13s %13s %7s %7s\n", "N", "phi", "pack_s", "collisions", "run_s",
              "cpu_s", "coll/wall_s", "coll/cpu_s", "best_cpu", "stale/c", "cross/c");
  for (const double size : sizes)
    for (const double phi : fractions) {
      const auto n = static_cast<std::size_t>(size);
      auto t0 = std::chrono::steady_clock::now();
      const Packing packing = random_packing(n, phi, 1);
      const double pack_s = seconds_since(t0);
      std::mt19937_64 rng(2);
      std::normal_distribution<double> g(0.0, 1.0);
      std::vector<Vec3> v(n), w(n);
      for (std::size_t i = 0; i < n; ++i) {
        v[i] = {g(rng) + packing.positions[i].y - 0.5 * packing.length, g(rng), g(rng)};
        w[i] = std::sqrt(1.0 / kInertia) * Vec3{g(rng), g(rng), g(rng)};
      }
      EngineParams params;
      params.length = packing.length;
      params.e_n = 0.8;
      params.e_t = 1.0;
      params.shear_rate = 1.0;
      Engine engine(params, packing.positions, v, w);
      const auto chunk = static_cast<std::uint64_t>(20.0 * n);
      for (int k = 0; k < 2; ++k) {
        if (engine.run(engine.collisions() + chunk, std::numeric_limits<double>::infinity()) != RunStatus::ok) {
          std::printf("%8zu %6.3f failed: %s\n", n, phi, engine.failure_message().c_str());
          return 1;
        }
        engine.sort_by_cell();
      }
      const double dt_sample = engine.time() * static_cast<double>(n) / static_cast<double>(engine.collisions());
      ShearBoxRecorder recorder(1.0);
      recorder.begin_block(engine.time());
      const std::uint64_t first = engine.collisions();
      const EngineStats before = engine.stats();
      double next_sample = engine.time();
      double run_s = 0.0, cpu_s = 0.0;
      std::vector<double> rates;  // per CPU second, one per segment
      for (int segment = 0; segment < repeat; ++segment) {
        const std::uint64_t start = engine.collisions();
        const auto target = start + static_cast<std::uint64_t>(per_particle * n);
        t0 = std::chrono::steady_clock::now();
        const std::clock_t cpu0 = std::clock();
        CALLGRIND_START_INSTRUMENTATION;
        while (engine.collisions() < target) {
          if (engine.run(std::min(target, engine.collisions() + chunk), next_sample, &recorder) != RunStatus::ok) {
            std::printf("%8zu %6.3f failed: %s\n", n, phi, engine.failure_message().c_str());
            return 1;
          }
          if (engine.time() >= next_sample) {
            recorder.sample(engine);
            next_sample += dt_sample;
          }
          if ((engine.collisions() - first) % chunk == 0) engine.sort_by_cell();
        }
        CALLGRIND_STOP_INSTRUMENTATION;
        run_s += seconds_since(t0);
        const double segment_cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
        cpu_s += segment_cpu_s;
        rates.push_back(static_cast<double>(engine.collisions() - start) / segment_cpu_s);
      }
      std::sort(rates.begin(), rates.end());
      const auto c = static_cast<double>(engine.collisions() - first);
      const auto per_collision = [&](std::uint64_t now, std::uint64_t then) { return static_cast<double>(now - then) / c; };
      std::printf("%8zu %6.3f %8.2f %11.0f %8.3f %8.3f %13.4g %13.4g %13.4g %7.3f %7.3f\n", n, phi, pack_s, c, run_s,
                  cpu_s, c / run_s, rates[rates.size() / 2], rates.back(),
                  per_collision(engine.stats().stale_events, before.stale_events),
                  per_collision(engine.stats().crossings, before.crossings));
      std::fflush(stdout);
    }
  return 0;
}
