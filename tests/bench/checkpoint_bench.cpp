// SPDX-License-Identifier: MIT
// Checkpoint cost of the DEM chute: time and peak memory of each rank while it writes the
// checkpoint of a flowing chute, and while it reads it back as a restart on as many ranks does.
// tests/bench/checkpoint_bench.sh runs it on 1, 2 and 4 ranks at 64 000 spheres.
//
//   mpiexec -n R checkpoint_bench [--particles N] [--warmup W] [--dir DIR]
//
// The chute is the lattice of lattice_chute.hpp stepped W steps (contacts and their springs
// formed). Memory is the rank's resident set (Linux /proc/self/status): its peak is reset (write
// 5 to /proc/self/clear_refs) before each phase, so VmHWM after the phase is the phase's own peak;
// "rise" is that peak over the resident set before the phase.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "../../src/app/state_checkpoint.hpp"
#include "../mpi/lattice_chute.hpp"
#include "bagnold/config/load.hpp"
#include "bagnold/diagnostics/bins.hpp"
#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/diagnostics/bin_sums.hpp"

namespace {

using namespace bagnold;

// A /proc/self/status field in MiB.
double status_mib(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::atof(line.c_str() + std::strlen(field) + 1) / 1024.0;
  return -1.0;
}

void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

struct Phase {
  double seconds = 0, peak_mib = 0, rise_mib = 0;
};

template <class F>
Phase measure(F&& phase) {
  MPI_Barrier(MPI_COMM_WORLD);
  reset_peak();
  const double before = status_mib("VmRSS:");
  const auto t0 = std::chrono::steady_clock::now();
  phase();
  MPI_Barrier(MPI_COMM_WORLD);
  Phase p;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.peak_mib = status_mib("VmHWM:");
  p.rise_mib = p.peak_mib - before;
  return p;
}

double argument(int argc, char** argv, const char* name, double fallback) {
  for (int k = 1; k + 1 < argc; ++k)
    if (std::strcmp(argv[k], name) == 0) return std::atof(argv[k + 1]);
  return fallback;
}

std::string text_argument(int argc, char** argv, const char* name, const char* fallback) {
  for (int k = 1; k + 1 < argc; ++k)
    if (std::strcmp(argv[k], name) == 0) return argv[k + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    auto comm = parallel::Communicator::world();
    const auto flowing = static_cast<std::size_t>(argument(argc, argv, "--particles", 64000));
    const int warmup = static_cast<int>(argument(argc, argv, "--warmup", 300));
    const std::string path = text_argument(argc, argv, "--dir", "/tmp") + "/checkpoint_bench.h5";
    const config::Scene scene = bench::lattice_scene(flowing);
    dem::State state = bench::lattice_chute(scene, flowing);
    bench::keep_block(state, comm.rank(), comm.size());
    dem::Engine engine(scene, state, comm);
    for (int n = 0; n < warmup; ++n) engine.step();
    engine.store();
    const double base_top = comm.max(diagnostics::base_top(state.particles));
    diagnostics::ChuteStatistics stats(scene, diagnostics::chute_bins(scene, base_top));
    const std::size_t block = diagnostics::BinSums(stats.bins().count).values().size();
    const std::uint64_t contacts = comm.sum(static_cast<std::uint64_t>(state.contacts.size()));
    const std::uint64_t particles = comm.sum(static_cast<std::uint64_t>(state.particles.n_owned));

    const Phase write = measure([&] {
      const io::CheckpointData data = app::rank_checkpoint(scene, state, stats.pack(), block,
                                                           engine.has_ownership() ? &engine.ownership() : nullptr, comm);
      io::write_checkpoint(path, data, MPI_COMM_WORLD);
    });
    std::size_t read_particles = 0;
    const Phase read = measure([&] {
      const io::CheckpointReader file(path, MPI_COMM_WORLD);
      const dem::State back = app::state_from_checkpoint(app::read_rank_share(file, comm.rank(), comm.size()).data, path);
      read_particles = back.particles.n_owned;
    });
    const std::vector<double> mine = {static_cast<double>(state.particles.n_owned), write.seconds, write.peak_mib,
                                      write.rise_mib, read.seconds, read.peak_mib, read.rise_mib,
                                      static_cast<double>(read_particles)};
    const std::vector<double> all = comm.gather(mine);
    if (comm.rank() == 0) {
      std::ifstream file(path, std::ios::binary | std::ios::ate);
      std::printf("ranks %d flowing %zu particles %llu contacts %llu file_mib %.2f path collective\n", comm.size(), flowing,
                  static_cast<unsigned long long>(particles), static_cast<unsigned long long>(contacts),
                  static_cast<double>(file.tellg()) / (1 << 20));
      for (std::size_t k = 0; k + mine.size() <= all.size(); k += mine.size())
        std::printf("  rank %zu owned %.0f write_s %.4f write_peak_mib %.1f write_rise_mib %.1f read_s %.4f "
                    "read_peak_mib %.1f read_rise_mib %.1f read_particles %.0f\n",
                    k / mine.size(), all[k], all[k + 1], all[k + 2], all[k + 3], all[k + 4], all[k + 5], all[k + 6],
                    all[k + 7]);
      std::remove(path.c_str());
    }
  }
  MPI_Finalize();
  return 0;
}
