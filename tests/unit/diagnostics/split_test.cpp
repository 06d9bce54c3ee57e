// SPDX-License-Identifier: MIT
// The reduction across ranks: particles and contacts split between two "ranks" by x, each rank
// holding copies of the other's particles it touches as foreign ghosts (ghost_source = -1) and
// reporting each cross pair from its own side, sum to the same bins as one rank fed everything
// (relative 1e-12).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/diagnostics/chute_statistics.hpp"
#include "../support/test_scene.hpp"

namespace bagnold::diagnostics {
namespace {

struct Pair {
  std::size_t i, j;
  double f_n, v_n;
  Vec3 f_t;
  bool is_new;
  std::array<double, 3> powers;
};

void report(ChuteStatistics& stats, const Particles& p, std::size_t i, std::size_t j, const Pair& c,
            double sign) {
  const Vec3 r = p.position[i] - p.position[j];
  contact::PairGeometry g{(1.0 / norm(r)) * r, norm(r), 1.0 - norm(r), c.v_n, {}, {}};
  contact::PairForce f;
  f.f_n = c.f_n;
  f.f_t = sign * c.f_t;
  f.power_normal = c.powers[0];
  f.power_tangential = c.powers[1];
  f.power_slip = c.powers[2];
  stats.contact(i, j, r, g, f, c.is_new);
}

TEST(Split, TwoRanksSumToOne) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const std::size_t count = 400;
  dem::State all;
  all.box.lx = 10.0;
  all.box.lz = 5.0;
  for (std::size_t k = 0; k < count; ++k)
    all.particles.add_owned(k, {10.0 * u(rng), 12.0 * u(rng), 5.0 * u(rng)}, {n(rng), n(rng), n(rng)},
                            {n(rng), n(rng), n(rng)}, k % 37 == 0);
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j)
      if (norm(all.particles.position[i] - all.particles.position[j]) < 1.0)
        pairs.push_back({i, j, 10.0 * u(rng), -u(rng), {n(rng), n(rng), n(rng)}, u(rng) < 0.3,
                         {u(rng), u(rng), u(rng)}});
  ASSERT_GT(pairs.size(), 100u);

  config::Scene scene = test::linear_scene(2e5, 0.8);
  const BinSpec bins{0.0, 1.0, 14, 10.0, 5.0};
  ChuteStatistics one(scene, bins);
  one.begin_sample(all);
  for (const Pair& c : pairs) report(one, all.particles, c.i, c.j, c, 1.0);
  one.end_sample(all);
  one.merge_sample([](std::vector<double>&) {});  // one rank
  const Reduced whole = one.reduce([](std::vector<double>&) {});

  // Rank r owns the particles with x < 5 (r = 0) or x >= 5 (r = 1), then foreign ghosts.
  dem::State part[2];
  std::vector<std::size_t> local[2];  // global index -> local index on each rank
  for (int r = 0; r < 2; ++r) {
    part[r].box = all.box;
    local[r].assign(count, SIZE_MAX);
    Particles& p = part[r].particles;
    for (std::size_t k = 0; k < count; ++k) {
      if ((all.particles.position[k].x >= 5.0) != (r == 1)) continue;
      local[r][k] = p.size();
      p.add_owned(k, all.particles.position[k], all.particles.velocity[k], all.particles.spin[k],
                  all.particles.frozen[k]);
    }
    for (const Pair& c : pairs)
      for (std::size_t k : {c.i, c.j})
        if (local[r][k] == SIZE_MAX) {
          local[r][k] = p.size();
          p.id.push_back(k);
          p.position.push_back(all.particles.position[k]);
          p.velocity.push_back(all.particles.velocity[k]);
          p.spin.push_back(all.particles.spin[k]);
          p.force.push_back({});
          p.torque.push_back({});
          p.frozen.push_back(all.particles.frozen[k]);
          p.ghost_source.push_back(-1);
        }
  }
  ChuteStatistics rank0(scene, bins), rank1(scene, bins);
  ChuteStatistics* rank[2] = {&rank0, &rank1};
  for (int r = 0; r < 2; ++r) {
    rank[r]->begin_sample(part[r]);
    const Particles& p = part[r].particles;
    for (const Pair& c : pairs) {
      const std::size_t li = local[r][c.i], lj = local[r][c.j];
      const bool owns_i = li < p.n_owned, owns_j = lj < p.n_owned;
      if (owns_i) report(*rank[r], p, li, lj, c, 1.0);
      else if (owns_j) report(*rank[r], p, lj, li, c, -1.0);  // the pair seen from j
    }
    rank[r]->end_sample(part[r]);
  }
  // merge_sample's collective, played by hand: each rank's sample sums are taken first, then
  // every rank merges with their sum.
  std::vector<double> sample_sums[2];
  for (int r = 0; r < 2; ++r) {
    ChuteStatistics copy = *rank[r];
    copy.merge_sample([&](std::vector<double>& v) { sample_sums[r] = v; });
  }
  for (int r = 0; r < 2; ++r)
    rank[r]->merge_sample([&](std::vector<double>& v) {
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = sample_sums[0][k] + sample_sums[1][k];
    });
  std::vector<double> from_rank1;
  rank1.reduce([&](std::vector<double>& v) { from_rank1 = v; });
  const Reduced split = rank0.reduce([&](std::vector<double>& v) {
    for (std::size_t k = 0; k < v.size(); ++k) v[k] += from_rank1[k];
  });

  const BinSums whole_sums = whole.total(), split_sums = split.total();
  const std::vector<double>& a = whole_sums.values();
  const std::vector<double>& b = split_sums.values();
  ASSERT_EQ(a.size(), b.size());
  double scale = 0.0;
  for (double x : a) scale = std::max(scale, std::abs(x));
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-12 * scale) << "entry " << k;
  EXPECT_NEAR(whole.series[0].kinetic_energy, split.series[0].kinetic_energy, 1e-12);
  EXPECT_NEAR(whole.series[0].mass_flux, split.series[0].mass_flux, 1e-12);
}

}  // namespace
}  // namespace bagnold::diagnostics
