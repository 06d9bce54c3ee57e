// SPDX-License-Identifier: MIT
// The Verlet list against the brute-force N^2 pair set under periodic images, after random
// moves; and the contact book round trip through a permutation of the particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "bagnold/neighbor/verlet_list.hpp"
#include "bagnold/parallel/halo.hpp"

namespace bagnold {
namespace {

using PairSet = std::set<std::pair<std::uint64_t, std::uint64_t>>;

Particles random_particles(std::size_t n, const Box& box, double height, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(0, box.lx), uy(0, height), uz(0, box.lz), coin(0, 1);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) p.add_owned(i, {ux(rng), uy(rng), uz(rng)}, {}, {}, coin(rng) < 0.2);
  return p;
}

PairSet brute_force(const Particles& p, const Box& box, double cutoff) {
  PairSet pairs;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::size_t j = i + 1; j < p.n_owned; ++j) {
      if (p.frozen[i] && p.frozen[j]) continue;
      Vec3 r = p.position[i] - p.position[j];
      r.x -= box.lx * std::round(r.x / box.lx);
      r.z -= box.lz * std::round(r.z / box.lz);
      if (norm(r) < cutoff) pairs.insert(std::minmax(p.id[i], p.id[j]));
    }
  return pairs;
}

PairSet listed(const Particles& p, const neighbor::VerletList& list) {
  PairSet pairs;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const auto key = std::minmax(p.id[i], p.id[list.second[k]]);
      EXPECT_LT(p.id[i], p.id[list.second[k]]) << "first must be the lower id";
      EXPECT_TRUE(pairs.insert(key).second) << "duplicate pair " << key.first << "," << key.second;
    }
  return pairs;
}

TEST(VerletList, EqualsBruteForceAcrossPeriodicImages) {
  std::mt19937_64 rng(3);
  const Box box{7.0, 5.0, 0.0};
  const double cutoff = 1.2;
  Particles p = random_particles(400, box, 6.0, rng);
  std::normal_distribution<double> move(0.0, 0.7);
  for (int round = 0; round < 5; ++round) {
    for (std::size_t i = 0; i < p.n_owned; ++i)
      p.position[i] += Vec3{move(rng), move(rng), move(rng)};
    parallel::Halo halo;
    parallel::build_periodic_ghosts(p, box, cutoff, halo);
    neighbor::CellGrid grid;
    neighbor::VerletList list;
    neighbor::build_verlet_list(p, cutoff, true, grid, list);
    const PairSet expected = brute_force(p, box, cutoff);
    EXPECT_GT(expected.size(), 500u);
    EXPECT_EQ(listed(p, list), expected) << "round " << round;
  }
}

// Built with the halo's image slots, every pair across a periodic face pairs the imaged particle
// itself, shifted: the same pairs with the same r_ij, to the bit, as the list over the ghost
// slots, none of which is referenced any more.
TEST(VerletList, ImagesBecomeShiftsOfTheirParticles) {
  std::mt19937_64 rng(5);
  const Box box{7.0, 5.0, 0.0};
  const double cutoff = 1.2;
  Particles p = random_particles(400, box, 6.0, rng);
  parallel::Halo halo;
  parallel::build_periodic_ghosts(p, box, cutoff, halo);
  neighbor::CellGrid grid;
  neighbor::VerletList plain, shifted;
  neighbor::build_verlet_list(p, cutoff, true, grid, plain);
  const neighbor::ImageSlots images{halo.receives[0].first, halo.sends[0].source, halo.sends[0].shift};
  neighbor::build_verlet_list(p, cutoff, true, grid, shifted, images);

  using Entry = std::tuple<std::uint64_t, std::uint64_t, double, double, double>;
  const auto entries = [&](const neighbor::VerletList& list, bool folded) {
    std::multiset<Entry> out;
    for (std::size_t k = 0; k < list.pairs(); ++k) {
      Vec3 r_j = p.position[list.second[k]];
      if (k >= list.direct) {
        EXPECT_LT(list.second[k], p.n_owned) << "an image entry pairs an owned particle";
        r_j += list.image_shift[k - list.direct];
      } else if (folded) {
        EXPECT_TRUE(list.second[k] < images.first || list.second[k] >= images.first + images.source.size())
            << "a direct entry still refers to an image slot";
      }
      const Vec3 r = p.position[list.first[k]] - r_j;
      out.insert({p.id[list.first[k]], p.id[list.second[k]], r.x, r.y, r.z});
    }
    return out;
  };
  EXPECT_EQ(plain.direct, plain.pairs());
  EXPECT_GT(shifted.pairs() - shifted.direct, 100u);
  EXPECT_EQ(entries(shifted, true), entries(plain, false));
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = shifted.image_offset[i]; k < shifted.image_offset[i + 1]; ++k)
      EXPECT_EQ(shifted.first[k], i);
}

TEST(VerletList, ContactBookSurvivesPermutation) {
  std::mt19937_64 rng(9);
  const Box box{6.0, 6.0, 0.0};
  Particles p = random_particles(300, box, 5.0, rng);
  parallel::Halo halo;
  parallel::build_periodic_ghosts(p, box, 1.2, halo);
  neighbor::CellGrid grid;
  neighbor::VerletList list;
  neighbor::build_verlet_list(p, 1.2, true, grid, list);
  std::map<std::pair<std::uint64_t, std::uint64_t>, Vec3> history;
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k)
      if (u(rng) > 0) {
        list.touching[k] = 1;
        list.u_t[k] = {u(rng), u(rng), u(rng)};
        history[{p.id[i], p.id[list.second[k]]}] = list.u_t[k];
      }
  neighbor::ContactBook book;
  neighbor::pack_contacts(p, list, book);
  std::vector<std::uint32_t> order(p.n_owned);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  neighbor::permute_owned(p, order);
  book.permute(order);
  parallel::build_periodic_ghosts(p, box, 1.2, halo);
  neighbor::build_verlet_list(p, 1.2, true, grid, list);
  neighbor::unpack_contacts(book, p, list);
  std::size_t found = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const auto it = history.find({p.id[i], p.id[list.second[k]]});
      ASSERT_EQ(list.touching[k], it != history.end());
      if (it == history.end()) continue;
      ++found;
      EXPECT_EQ(list.u_t[k].x, it->second.x);
      EXPECT_EQ(list.u_t[k].z, it->second.z);
    }
  EXPECT_EQ(found, history.size());
}

// The spatial order is a permutation that runs through the cells with the axis of fewest cells
// fastest and that of most slowest: on a tall column (y) that is wide in x and narrow in z,
// the sorted particles' y cell never decreases, and within a y layer neither does the x cell.
TEST(SpatialOrder, TallestAxisSlowestNarrowestFastest) {
  std::mt19937_64 rng(11);
  const Box box{12.0, 3.0};
  Particles p = random_particles(3000, box, 40.0, rng);
  const double cell = 1.2;
  const auto order = neighbor::spatial_order(p, cell);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> identity(p.n_owned);
  std::iota(identity.begin(), identity.end(), 0u);
  ASSERT_EQ(sorted, identity);
  neighbor::CellGrid grid;
  grid.build(p.position, p.n_owned, cell);
  ASSERT_GT(grid.dims()[1], grid.dims()[0]);
  ASSERT_GT(grid.dims()[0], grid.dims()[2]);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto a = grid.coords_of(p.position[order[k - 1]]), b = grid.coords_of(p.position[order[k]]);
    ASSERT_LE(a[1], b[1]) << "at " << k;
    if (a[1] == b[1]) {
      ASSERT_LE(a[0], b[0]) << "at " << k;
    }
    if (a[1] == b[1] && a[0] == b[0]) {
      ASSERT_LE(a[2], b[2]) << "at " << k;
    }
  }
}

}  // namespace
}  // namespace bagnold
