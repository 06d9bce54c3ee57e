// SPDX-License-Identifier: MIT
// A small sheared chute run on 1, 2 and 4 ranks gives what one rank gives: positions within
// 1e-9 d (grid with cuts moved at every list build, grid cut in x, METIS), one tangential history
// per pair equal to one rank's, the same height profiles; the free-surface layer stays balanced
// under the grid; and a stored state continues bit for bit on the same ranks.
//
// The chute: 400 flowing spheres poured on a 10 d x 5 d base of 100 (linear law with tangential
// spring and Coulomb cap, k_n = 2e4 so that the pour is quick), tilted to 24 degrees and given a
// shear u_x = y - y_base plus random velocities and spins, so that in 500 steps particles cross
// cuts and periodic faces and make and break contacts.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "bagnold/config/load.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/diagnostics/bins.hpp"
#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/setup/chute.hpp"
#include "support.hpp"

namespace bagnold {
namespace {

constexpr int kSteps = 500;

config::Scene chute_scene(config::Partitioner partitioner, std::array<std::int64_t, 2> grid, double threshold) {
  config::Scene s;
  s.particles.count = 400;
  s.box.base_x = 10.0;
  s.box.base_z = 5.0;
  s.contact.k_n = 2e4;
  s.contact.e_n = 0.8;
  s.contact.mu = 0.5;
  s.neighbor.skin = 0.1;
  s.parallel.partitioner = partitioner;
  s.parallel.grid = grid;
  s.parallel.rebalance_threshold = threshold;
  config::resolve(s);
  return s;
}

// The poured, tilted and sheared chute, made once per process (the same on every rank).
const dem::State& start_state() {
  static const dem::State state = [] {
    const auto scene = chute_scene(config::Partitioner::grid, {0, 0}, 1.1);
    dem::State s = setup::pour_chute(scene, [](const std::string&) {});
    const double base = diagnostics::base_top(s.particles);
    Particles& p = s.particles;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (p.frozen[i]) continue;
      std::mt19937_64 rng(p.id[i]);
      std::normal_distribution<double> n(0.0, 0.2);
      p.velocity[i] = {p.position[i].y - base + n(rng), n(rng), n(rng)};
      p.spin[i] = {n(rng), n(rng), n(rng)};
    }
    return s;
  }();
  return state;
}

struct Outcome {
  dem::State state;  // this rank's at the end
  double max_imbalance = 0.0;
  std::uint64_t rebalances = 0, rebuilds = 0, migrated_bytes = 0;
};

// Runs `steps` from `from` (this rank's block of it, or all of it with a serial communicator).
Outcome run(const config::Scene& scene, const dem::State& from, parallel::Communicator comm, int steps,
        diagnostics::ChuteStatistics* stats = nullptr) {
  Outcome r{from};
  test::keep_block(r.state.particles, r.state.contacts, comm);
  r.state.position_at_build.clear();
  dem::Engine engine(scene, r.state, comm);
  for (int n = 0; n < steps; ++n) {
    const bool sample = stats && n % 25 == 24;
    if (sample) stats->begin_sample(r.state);
    engine.step(sample ? stats : nullptr);
    if (sample) {
      stats->end_sample(r.state);
      stats->merge_sample([&comm](std::vector<double>& v) { comm.sum(v); });
    }
    r.max_imbalance = std::max(r.max_imbalance, engine.imbalance());
  }
  engine.store();
  r.rebalances = engine.rebalances();
  r.rebuilds = engine.rebuilds();
  r.migrated_bytes = comm.sum(engine.communicator().traffic().migrate);
  return r;
}

double worst_difference(const std::map<std::uint64_t, Vec3>& a, const std::map<std::uint64_t, Vec3>& b, const Box& box) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (const auto& [id, r] : a) worst = std::max(worst, norm(test::periodic_difference(r, b.at(id), box)));
  return worst;
}

void expect_one_rank_trajectory(const config::Scene& scene) {
  auto comm = parallel::Communicator::world();
  const Outcome one = run(scene, start_state(), parallel::Communicator::serial(), kSteps);
  const Outcome many = run(scene, start_state(), comm, kSteps);
  const auto expected = test::gather_by_id(one.state.particles, one.state.particles.position, parallel::Communicator::serial());
  const auto got = test::gather_by_id(many.state.particles, many.state.particles.position, comm);
  EXPECT_GT(many.rebuilds, 10u);  // the flow moved: lists rebuilt, particles migrated
  EXPECT_EQ(many.migrated_bytes > 0, comm.size() > 1);
  if (comm.rank() == 0) {
    EXPECT_LT(worst_difference(expected, got, one.state.box), 1e-9);
  }
}

TEST(Chute, GridWithMovingCutsMatchesOneRank) {
  // Threshold 1: new cuts at every list build, so particles migrate at every one.
  expect_one_rank_trajectory(chute_scene(config::Partitioner::grid, {0, 0}, 1.0));
}

TEST(Chute, GridCutInXMatchesOneRank) {
  const int ranks = parallel::Communicator::world().size();
  if (ranks % 2) GTEST_SKIP() << "needs an even number of ranks";
  expect_one_rank_trajectory(chute_scene(config::Partitioner::grid, {2, ranks / 2}, 1.1));
}

TEST(Chute, MetisMatchesOneRank) { expect_one_rank_trajectory(chute_scene(config::Partitioner::metis, {0, 0}, 1.1)); }

// (first id, partner id) -> u_t of every stored contact, gathered on rank 0.
std::map<std::pair<std::uint64_t, std::uint64_t>, Vec3> histories(const dem::State& s, const parallel::Communicator& comm) {
  std::vector<std::uint64_t> pairs;
  std::vector<double> u;
  const Particles& p = s.particles;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t b = s.contacts.offset[i]; b < s.contacts.offset[i + 1]; ++b) {
      pairs.insert(pairs.end(), {p.id[i], s.contacts.partner_id[b]});
      u.insert(u.end(), {s.contacts.u_t[b].x, s.contacts.u_t[b].y, s.contacts.u_t[b].z});
    }
  pairs = comm.gather(pairs);
  u = comm.gather(u);
  std::map<std::pair<std::uint64_t, std::uint64_t>, Vec3> out;
  for (std::size_t k = 0; k < pairs.size() / 2; ++k)
    EXPECT_TRUE(out.emplace(std::pair{pairs[2 * k], pairs[2 * k + 1]}, Vec3{u[3 * k], u[3 * k + 1], u[3 * k + 2]}).second)
        << "pair " << pairs[2 * k] << "-" << pairs[2 * k + 1] << " has two histories";
  return out;
}

TEST(Chute, OneTangentialHistoryPerPair) {
  auto comm = parallel::Communicator::world();
  const auto scene = chute_scene(config::Partitioner::grid, {0, 0}, 1.0);
  const auto one = histories(run(scene, start_state(), parallel::Communicator::serial(), kSteps).state,
                             parallel::Communicator::serial());
  const auto many = histories(run(scene, start_state(), comm, kSteps).state, comm);
  if (comm.rank() != 0) return;
  EXPECT_GT(one.size(), 300u);
  ASSERT_EQ(one.size(), many.size());
  double worst = 0.0;
  for (const auto& [pair, u] : one) {
    ASSERT_TRUE(many.count(pair)) << "pair " << pair.first << "-" << pair.second;
    worst = std::max(worst, norm(u - many.at(pair)));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Chute, ProfilesMatchOneRank) {
  auto comm = parallel::Communicator::world();
  const auto scene = chute_scene(config::Partitioner::metis, {0, 0}, 1.1);
  const auto bins = diagnostics::chute_bins(scene, diagnostics::base_top(start_state().particles));
  diagnostics::ChuteStatistics one(scene, bins), many(scene, bins);
  run(scene, start_state(), parallel::Communicator::serial(), kSteps, &one);
  run(scene, start_state(), comm, kSteps, &many);
  const auto a = one.reduce([](std::vector<double>&) {});
  const auto b = many.reduce([&comm](std::vector<double>& v) { comm.sum(v); });
  const std::vector<double> x = a.total().values(), y = b.total().values();
  ASSERT_EQ(x.size(), y.size());
  double scale = 0.0;
  for (double v : x) scale = std::max(scale, std::abs(v));
  std::uint64_t differ = 0;
  for (std::size_t k = 0; k < x.size(); ++k) differ += std::abs(x[k] - y[k]) > 1e-9 * scale;
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(a.total().at(3, diagnostics::field::contacts), 0.0);
  ASSERT_EQ(a.series.size(), b.series.size());
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    EXPECT_NEAR(a.series[k].kinetic_energy, b.series[k].kinetic_energy, 1e-9 * a.series[k].kinetic_energy);
    EXPECT_NEAR(a.series[k].mass_flux, b.series[k].mass_flux, 1e-9 * std::abs(a.series[k].mass_flux));
  }
}

TEST(Chute, FreeSurfaceLayerStaysBalancedUnderTheGrid) {
  auto comm = parallel::Communicator::world();
  const auto scene = chute_scene(config::Partitioner::grid, {1, comm.size()}, 1.1);
  const Outcome r = run(scene, start_state(), comm, kSteps);
  EXPECT_LE(r.max_imbalance, 1.1);
  // What equal-height slabs between the lowest and highest particle would give, for the record.
  const auto y = test::gather_by_id(r.state.particles, r.state.particles.position, comm);
  if (comm.rank() == 0 && comm.size() > 1) {
    double lo = 1e300, hi = -1e300;
    for (const auto& [id, at] : y) lo = std::min(lo, at.y), hi = std::max(hi, at.y);
    std::vector<double> count(comm.size(), 0.0);
    for (const auto& [id, at] : y) count[std::min<std::size_t>(comm.size() - 1, static_cast<std::size_t>((at.y - lo) / (hi - lo) * comm.size()))] += 1.0;
    std::printf("[ imbalance ] moving cuts %.3f (rebalanced %llu times), equal-height slabs %.3f\n", r.max_imbalance,
                static_cast<unsigned long long>(r.rebalances), *std::max_element(count.begin(), count.end()) / (y.size() / comm.size()));
  }
}

TEST(Chute, StoredStateContinuesBitForBitOnTheSameRanks) {
  auto comm = parallel::Communicator::world();
  const auto scene = chute_scene(config::Partitioner::metis, {0, 0}, 1.0);
  const Outcome whole = run(scene, start_state(), comm, kSteps);

  dem::State half = start_state();
  test::keep_block(half.particles, half.contacts, comm);
  half.position_at_build.clear();
  parallel::OwnershipMap map;
  {
    dem::Engine engine(scene, half, comm);
    for (int n = 0; n < kSteps / 2; ++n) engine.step();
    engine.store();
    map = engine.ownership();
  }
  dem::State resumed = half;  // what a checkpoint holds, on each rank
  dem::Engine engine(scene, resumed, comm);
  engine.adopt_ownership(map);
  for (int n = kSteps / 2; n < kSteps; ++n) engine.step();
  std::uint64_t differ = resumed.particles.n_owned != whole.state.particles.n_owned;
  for (std::size_t i = 0; !differ && i < resumed.particles.n_owned; ++i) {
    differ += resumed.particles.id[i] != whole.state.particles.id[i];
    differ += resumed.particles.position[i].x != whole.state.particles.position[i].x;
    differ += resumed.particles.velocity[i].y != whole.state.particles.velocity[i].y;
    differ += resumed.particles.spin[i].z != whole.state.particles.spin[i].z;
  }
  EXPECT_EQ(comm.sum(differ), 0u);
}

}  // namespace
}  // namespace bagnold
