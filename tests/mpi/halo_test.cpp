// SPDX-License-Identifier: MIT
// The ghost verbs on 1, 2 and 4 ranks: ghosts carry their sender's stamp and sit at a periodic
// image of their particle; every pair within the halo width is seen by the owner of its lower-id
// particle, exactly once over all ranks; reverse accumulation adds every ghost's force to its
// owner; contact records reach the owners of the copies they belong to.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "bagnold/neighbor/verlet_list.hpp"
#include "bagnold/parallel/partition.hpp"
#include "support.hpp"

namespace bagnold {
namespace {

constexpr double kWidth = 1.2;
const Box kBox{10.0, 5.0, 0.0};

// 1500 random particles shared among the ranks by a partitioner, with their ghosts.
struct Distributed {
  parallel::Communicator comm = parallel::Communicator::world();
  Particles all = test::random_particles(1500, kBox, 12.0, 5);
  Particles p = all;
  neighbor::ContactBook book;
  parallel::OwnershipMap map;
  parallel::Halo halo;

  explicit Distributed(config::Partitioner partitioner = config::Partitioner::grid) {
    test::keep_block(p, book, comm);
    config::ParallelSpec spec;
    spec.partitioner = partitioner;
    map = parallel::make_partitioner(spec, kBox, kWidth)->partition(p, {}, comm);
    comm.migrate(p, book, map, kBox);
    comm.build_ghosts(p, kBox, kWidth, map, halo);
  }
  int owner_of(std::size_t g) const {
    return p.ghost_source[g] >= 0 ? comm.rank() : map.rank_of(all.position[p.id[g]]);
  }
};

TEST(Halo, GhostsCarryTheSendersStamp) {
  Distributed d;
  Particles& p = d.p;
  const double rank = d.comm.rank();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double id = static_cast<double>(p.id[i]);
    p.position[i] += Vec3{1e-3 * std::sin(id), 1e-3 * std::cos(id), 0.0};  // a step's move
    p.velocity[i] = {rank, id, 0.0};
    p.spin[i] = {-rank, 2.0 * id, 0.0};
    p.kick[i] = {rank + 0.5, 0.0, id};
    p.spin_kick[i] = {0.0, rank - 0.5, -id};
  }
  d.comm.update_ghosts(p, d.halo, parallel::Fields::tangential);
  std::uint64_t errors = 0, copies = 0;
  for (std::size_t g = p.n_owned; g < p.size(); ++g) {
    const double owner = d.owner_of(g), id = static_cast<double>(p.id[g]);
    const bool copy = p.ghost_source[g] < 0;
    copies += copy;
    errors += copy && owner == rank;  // a copy comes from another rank
    errors += p.velocity[g].x != owner || p.velocity[g].y != id || p.spin[g].x != -owner ||
              p.spin[g].y != 2.0 * id || p.kick[g].x != owner + 0.5 || p.kick[g].z != id ||
              p.spin_kick[g].y != owner - 0.5 || p.spin_kick[g].z != -id;
    const Vec3 moved = d.all.position[p.id[g]] + Vec3{1e-3 * std::sin(id), 1e-3 * std::cos(id), 0.0};
    errors += norm(test::periodic_difference(p.position[g], moved, kBox)) > 1e-12;
    const Vec3 shift = p.position[g] - moved;
    errors += !copy && norm(shift) < 1.0;  // an image is displaced by a period
  }
  EXPECT_EQ(d.comm.sum(errors), 0u);
  const std::uint64_t all_copies = d.comm.sum(copies);
  EXPECT_EQ(all_copies > 0, d.comm.size() > 1);
}

TEST(Halo, EveryPairIsSeenOnceByItsFirstsOwner) {
  Distributed d;
  neighbor::CellGrid grid;
  neighbor::VerletList list;
  neighbor::build_verlet_list(d.p, kWidth, false, grid, list);
  std::vector<std::uint64_t> pairs;
  std::uint64_t errors = 0;
  for (std::size_t i = 0; i < d.p.n_owned; ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::uint32_t j = list.second[k];
      pairs.insert(pairs.end(), {d.p.id[i], d.p.id[j]});
      // The partner sits at the nearest image: the distance is the periodic one.
      const Vec3 periodic = test::periodic_difference(d.all.position[d.p.id[i]], d.all.position[d.p.id[j]], kBox);
      errors += std::abs(norm(d.p.position[i] - d.p.position[j]) - norm(periodic)) > 1e-12;
    }
  EXPECT_EQ(d.comm.sum(errors), 0u);
  pairs = d.comm.gather(pairs);
  if (d.comm.rank() != 0) return;
  std::set<std::pair<std::uint64_t, std::uint64_t>> listed, expected;
  for (std::size_t k = 0; k < pairs.size(); k += 2) EXPECT_TRUE(listed.insert({pairs[k], pairs[k + 1]}).second);
  const Particles& a = d.all;
  for (std::size_t i = 0; i < a.n_owned; ++i)
    for (std::size_t j = i + 1; j < a.n_owned; ++j)
      if (norm(test::periodic_difference(a.position[i], a.position[j], kBox)) < kWidth) expected.insert({i, j});
  EXPECT_GT(expected.size(), 3000u);
  EXPECT_EQ(listed, expected);
}

TEST(Halo, ReverseAccumulationAddsEveryGhostToItsOwner) {
  for (const auto fields : {parallel::Fields::normal, parallel::Fields::tangential}) {
    Distributed d;
    Particles& p = d.p;
    const double rank = d.comm.rank();
    std::vector<std::uint64_t> held;  // (id, holder) of every ghost
    for (std::size_t g = p.n_owned; g < p.size(); ++g) {
      p.force[g] = {1.0, rank + 1.0, 0.0};
      p.torque[g] = {0.0, 0.0, rank + 1.0};
      held.insert(held.end(), {p.id[g], static_cast<std::uint64_t>(rank)});
    }
    d.comm.reverse_accumulate(p, d.halo, fields);
    const auto force = test::gather_by_id(p, p.force, d.comm);
    const auto torque = test::gather_by_id(p, p.torque, d.comm);
    held = d.comm.gather(held);
    if (d.comm.rank() != 0) continue;
    std::map<std::uint64_t, Vec3> expected;
    for (std::size_t k = 0; k < held.size(); k += 2) expected[held[k]] += Vec3{1.0, held[k + 1] + 1.0, 0.0};
    for (const auto& [id, f] : force) {
      const Vec3 e = expected.count(id) ? expected[id] : Vec3{};
      EXPECT_EQ(f.x, e.x) << "id " << id;
      EXPECT_EQ(f.y, e.y) << "id " << id;
      EXPECT_EQ(torque.at(id).z, fields == parallel::Fields::tangential ? e.y : 0.0) << "id " << id;
    }
  }
}

TEST(Halo, RecordsReachTheOwnersOfCopies) {
  Distributed d;
  const Particles& p = d.p;
  std::vector<std::uint32_t> ghosts;
  std::vector<double> payload;
  for (std::size_t g = p.n_owned; g < p.size(); ++g)
    if (p.ghost_source[g] < 0) {
      ghosts.push_back(static_cast<std::uint32_t>(g));
      payload.insert(payload.end(), {static_cast<double>(p.id[g]), static_cast<double>(d.comm.rank())});
    }
  std::vector<std::uint32_t> arrived;
  std::vector<double> arrived_payload;
  d.comm.reverse_send(d.halo, ghosts, payload, 2, arrived, arrived_payload);
  std::uint64_t errors = 0;
  for (std::size_t k = 0; k < arrived.size(); ++k) {
    errors += arrived[k] >= p.n_owned || static_cast<double>(p.id[arrived[k]]) != arrived_payload[2 * k];
    errors += arrived_payload[2 * k + 1] == d.comm.rank();
  }
  EXPECT_EQ(d.comm.sum(errors), 0u);
  EXPECT_EQ(d.comm.sum(static_cast<std::uint64_t>(arrived.size())), d.comm.sum(static_cast<std::uint64_t>(ghosts.size())));
}

}  // namespace
}  // namespace bagnold
