// SPDX-License-Identifier: MIT
// Helpers of the MPI tests: the same random particles on every rank, a rank's block of them, and
// per-particle values gathered by id on rank 0.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "bagnold/core/reorder.hpp"
#include "bagnold/neighbor/verlet_list.hpp"
#include "bagnold/parallel/communicator.hpp"

namespace bagnold::test {

// n spheres at uniform random places in [0, lx) x [0, height) x [0, lz), ids 0..n-1, the same on
// every rank (overlaps do not matter to the exchange).
inline Particles random_particles(std::size_t n, const Box& box, double height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (std::size_t k = 0; k < n; ++k) p.add_owned(k, {box.lx * u(rng), height * u(rng), box.lz * u(rng)});
  return p;
}

// Keeps block `rank` of the owned particles (and of the book, when it has one entry list per
// particle): how a state that every rank holds whole is first shared.
inline void keep_block(Particles& p, neighbor::ContactBook& book, const parallel::Communicator& comm) {
  const std::size_t n = p.n_owned, r = static_cast<std::size_t>(comm.rank()), ranks = static_cast<std::size_t>(comm.size());
  std::vector<std::uint32_t> block;
  for (std::size_t i = n * r / ranks; i < n * (r + 1) / ranks; ++i) block.push_back(static_cast<std::uint32_t>(i));
  if (book.offset.size() == n + 1) book.permute(block);
  else book.offset.assign(block.size() + 1, 0);
  neighbor::permute_owned(p, block);
  p.n_owned = block.size();
  p.ghost_source.assign(p.n_owned, -1);
}

// field[i] of the owned particles of all ranks, by id, on rank 0 (empty elsewhere).
inline std::map<std::uint64_t, Vec3> gather_by_id(const Particles& p, const std::vector<Vec3>& field,
                                                  const parallel::Communicator& comm) {
  std::vector<std::uint64_t> ids(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(p.n_owned));
  std::vector<double> values;
  for (std::size_t i = 0; i < p.n_owned; ++i) values.insert(values.end(), {field[i].x, field[i].y, field[i].z});
  ids = comm.gather(ids);
  values = comm.gather(values);
  std::map<std::uint64_t, Vec3> out;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    EXPECT_TRUE(out.emplace(ids[k], Vec3{values[3 * k], values[3 * k + 1], values[3 * k + 2]}).second)
        << "id " << ids[k] << " owned twice";
  }
  return out;
}

// a - b with x and z taken to the nearest periodic image.
inline Vec3 periodic_difference(Vec3 a, const Vec3& b, const Box& box) {
  a -= b;
  a.x -= box.lx * std::round(a.x / box.lx);
  a.z -= box.lz * std::round(a.z / box.lz);
  return a;
}

}  // namespace bagnold::test
