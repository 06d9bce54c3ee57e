// SPDX-License-Identifier: MIT
// Migration on 1, 2 and 4 ranks: particles displaced across cuts and across the periodic faces,
// then migrated under grid and METIS maps, end on the owner of their column, each id exactly
// once, with their contact-book entries and half kicks; both partitioners balance the counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "bagnold/parallel/partition.hpp"
#include "support.hpp"

namespace bagnold {
namespace {

const Box kBox{10.0, 5.0, 0.0};
constexpr std::size_t kCount = 1500;

Vec3 stamp(std::uint64_t id) { return {static_cast<double>(id), 0.5 * id, -1.0 * id}; }

TEST(Migration, KeepsEveryIdOnceWithItsHistory) {
  auto comm = parallel::Communicator::world();
  Particles p = test::random_particles(kCount, kBox, 12.0, 7);
  neighbor::ContactBook book;
  book.offset = {0};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.kick[i] = stamp(p.id[i]);
    p.spin_kick[i] = -1.0 * stamp(p.id[i]);
    for (const std::uint64_t partner : {p.id[i] + 1, p.id[i] + 7}) {
      book.partner_id.push_back(partner);
      book.u_t.push_back(stamp(p.id[i] + partner));
    }
    book.offset.push_back(static_cast<std::uint32_t>(book.size()));
  }
  test::keep_block(p, book, comm);

  for (int round = 0; round < 4; ++round) {
    config::ParallelSpec spec;
    spec.partitioner = round % 2 ? config::Partitioner::metis : config::Partitioner::grid;
    if (round == 2 && comm.size() % 2 == 0) spec.grid = {2, comm.size() / 2};  // cuts in x too
    // Drift of up to 1.5 d: across cuts, and out of the box through the periodic x faces.
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const double a = 0.37 * static_cast<double>(p.id[i]) + round;
      p.position[i] += Vec3{1.5 * std::sin(a), 1.5 * std::cos(1.3 * a), 0.3 * std::sin(2.1 * a)};
    }
    const auto map = parallel::make_partitioner(spec, kBox, 1.2)->partition(p, {}, comm);
    comm.migrate(p, book, map, kBox);

    std::uint64_t errors = 0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      errors += map.rank_of(p.position[i]) != comm.rank();
      errors += p.kick[i].x != stamp(p.id[i]).x || p.spin_kick[i].z != -stamp(p.id[i]).z;
      errors += book.offset[i + 1] - book.offset[i] != 2;
      for (std::uint32_t b = book.offset[i]; b < book.offset[i + 1]; ++b) {
        const std::uint64_t partner = book.partner_id[b];
        errors += (partner != p.id[i] + 1 && partner != p.id[i] + 7) || book.u_t[b].y != stamp(p.id[i] + partner).y;
      }
    }
    EXPECT_EQ(comm.sum(errors), 0u) << "round " << round;
    const auto ids = comm.gather(std::vector<std::uint64_t>(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(p.n_owned)));
    if (comm.rank() == 0) {
      std::vector<std::uint64_t> sorted = ids, expected(kCount);
      std::sort(sorted.begin(), sorted.end());
      std::iota(expected.begin(), expected.end(), 0u);
      EXPECT_EQ(sorted, expected) << "round " << round;
    }
  }
}

TEST(Migration, PartitionersBalanceTheCounts) {
  auto comm = parallel::Communicator::world();
  for (const auto partitioner : {config::Partitioner::grid, config::Partitioner::metis}) {
    Particles p = test::random_particles(kCount, kBox, 12.0, 3);
    // Denser below, as under a free surface: the lower half holds three quarters.
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (i % 2) p.position[i].y *= 0.5;
    neighbor::ContactBook book;
    test::keep_block(p, book, comm);
    config::ParallelSpec spec;
    spec.partitioner = partitioner;
    const auto map = parallel::make_partitioner(spec, kBox, 1.2)->partition(p, {}, comm);
    comm.migrate(p, book, map, kBox);
    const double imbalance = parallel::imbalance(p.n_owned, comm);
    // The grid cuts at quantiles (within a few particles); METIS balances whole columns of
    // ~20 particles each.
    EXPECT_LE(imbalance, partitioner == config::Partitioner::grid ? 1.02 : 1.15);
  }
}

}  // namespace
}  // namespace bagnold
