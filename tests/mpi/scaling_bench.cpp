// SPDX-License-Identifier: MIT
// Strong scaling of the DEM chute: wall time per step and bytes sent per step per rank, for one
// size on however many ranks it is started with. tests/bench/mpi_scaling.sh runs it on 1 and 2 ranks for
// 16 000 and 64 000 particles and prints the speedups.
//
//   mpiexec -n R scaling_bench [--particles N] [--steps S] [--warmup W] [--independent] [--per-rank]
//
// --independent: each rank steps a chute of its own, N/R particles on one rank, all at once; the
// time per step is the slowest rank's. That is what the same cores give without any halo, the
// ceiling of the R-rank speedup on this machine (shared caches, memory bandwidth, a hypervisor
// that slows one core down). --per-rank: each rank's pair, list, integration and ghost times.
//
// The chute is built without a pour (lattice_chute.hpp), gravity at 24 degrees, the default
// contact law (linear, tangential spring, Coulomb cap, k_n = 2e5) and skin.
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bagnold/config/load.hpp"
#include "bagnold/dem/engine.hpp"
#include "lattice_chute.hpp"

namespace {

using namespace bagnold;

double argument(int argc, char** argv, const char* name, double fallback) {
  for (int k = 1; k + 1 < argc; ++k)
    if (std::strcmp(argv[k], name) == 0) return std::atof(argv[k + 1]);
  return fallback;
}

bool flag(int argc, char** argv, const char* name) {
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], name) == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    auto comm = parallel::Communicator::world();
    const bool independent = flag(argc, argv, "--independent");
    const auto total = static_cast<std::size_t>(argument(argc, argv, "--particles", 16000));
    const std::size_t flowing = independent ? total / comm.size() : total;
    const int steps = static_cast<int>(argument(argc, argv, "--steps", 500));
    const int warmup = static_cast<int>(argument(argc, argv, "--warmup", 300));
    const config::Scene scene = bench::lattice_scene(flowing);
    dem::State state = bench::lattice_chute(scene, flowing);
    if (!independent) bench::keep_block(state, comm.rank(), comm.size());
    dem::Engine engine(scene, state, independent ? parallel::Communicator::serial() : comm);
    for (int n = 0; n < warmup; ++n) engine.step();
    const parallel::Traffic before = engine.communicator().traffic();
    const auto rebuilds_before = engine.rebuilds();
    const dem::Timers timers_before = engine.timers();
    MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = std::chrono::steady_clock::now();
    for (int n = 0; n < steps; ++n) engine.step();
    MPI_Barrier(MPI_COMM_WORLD);
    // Independent runs end at different times: the slowest one's.
    const double wall = comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    const parallel::Traffic& after = engine.communicator().traffic();
    const double per_step = static_cast<double>(after.per_step() - before.per_step()) / steps;
    const double at_builds = static_cast<double>((after.migrate - before.migrate) + (after.build_ghosts - before.build_ghosts));
    const auto rebuilds = engine.rebuilds() - rebuilds_before;
    const double ghosts = comm.sum(static_cast<double>(state.particles.n_ghost())) / comm.size();
    const double bytes_mean = comm.sum(per_step) / comm.size(), bytes_max = comm.max(per_step);
    const double build_bytes = comm.sum(at_builds) / comm.size() / std::max<double>(1.0, static_cast<double>(rebuilds));
    const double imbalance = parallel::imbalance(state.particles.n_owned, comm);
    // This rank's seconds per step: pair loop, lists, integration, ghost verbs (exchange and waits).
    const dem::Timers& t = engine.timers();
    const std::vector<double> mine = {(t.pair - timers_before.pair) / steps, (t.neighbor - timers_before.neighbor) / steps,
                                      (t.integrate - timers_before.integrate) / steps,
                                      (t.ghosts - timers_before.ghosts) / steps};
    // Compute (pair loop, lists, integration) apart from exchange and waiting (ghost verbs), the
    // busiest rank's: on a loaded machine the waits grow, the compute share does not.
    const double compute = comm.max(mine[0] + mine[1] + mine[2]);
    const double exchange = comm.max(mine[3]);
    // The pair loop's work on the busiest rank over the mean: list entries and contacts (the
    // balance above counts particles, frozen ones included).
    const auto& list = engine.list();
    double contacts = 0.0;
    for (std::size_t k = 0; k < list.pairs(); ++k) contacts += list.touching[k];
    const auto busiest = [&](double x) { return comm.max(x) / (comm.sum(x) / comm.size()); };
    const double entries_balance = busiest(static_cast<double>(list.pairs())), contacts_balance = busiest(contacts);
    if (comm.rank() == 0)
      std::printf("ranks %d%s particles %zu base %.0fx%.0f steps %d wall_s %.4f s_per_step %.6e particle_steps_per_s %.4e "
                  "ghosts_per_rank %.0f bytes_per_step_per_rank %.0f (max %.0f) rebuilds %llu bytes_per_rebuild_per_rank %.0f "
                  "imbalance %.3f entries_balance %.3f contacts_balance %.3f compute_s_per_step %.6e "
                  "exchange_s_per_step %.6e\n",
                  comm.size(), independent ? " independent" : "", total, scene.box.base_x, scene.box.base_z, steps, wall,
                  wall / steps, static_cast<double>(total) * steps / wall,
                  ghosts, bytes_mean, bytes_max, static_cast<unsigned long long>(rebuilds), build_bytes, imbalance,
                  entries_balance, contacts_balance, compute, exchange);
    if (flag(argc, argv, "--per-rank")) {
      const std::vector<double> all = comm.gather(mine);  // on rank 0: 4 per rank, in rank order
      for (std::size_t k = 0; k + 3 < all.size(); k += 4)
        std::printf("  rank %zu pair %.3e neighbor %.3e integrate %.3e ghosts %.3e\n", k / 4, all[k], all[k + 1],
                    all[k + 2], all[k + 3]);
    }
  }
  MPI_Finalize();
  return 0;
}
