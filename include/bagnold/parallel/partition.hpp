// SPDX-License-Identifier: MIT
// Partitioners: the owned particles of all ranks (and, for METIS, their contacts) -> a new
// ownership map. Two of them behind one interface (scene key parallel.partitioner):
//
//   grid   Px x Py ranks (parallel.grid, or chosen to cut the least interface): x cut into Px
//          equal slabs (the flow is homogeneous in x), y cut by Py - 1 planes placed at the
//          quantiles of the particles' heights, so every rank holds about N / (Px Py) particles.
//          Equal-height slabs would leave the ranks above the free surface nearly empty.
//   metis  a METIS k-way partition (METIS_PartGraphKway) of the graph of x-y columns of about
//          one list cutoff on a side: vertex weight = particles in the column, edge weight
//          = 1 + touching pairs between the two columns (8-neighbourhood, periodic in x).
//
// The engine calls partition() at the first list build and again at a build where
// imbalance() exceeds parallel.rebalance_threshold. Both are collective and give the same map on
// every rank.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "bagnold/config/scene.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "bagnold/parallel/ownership.hpp"

namespace bagnold::parallel {

// A touching pair's two centres (x not wrapped), for the METIS edge weights.
struct Link {
  Vec3 a, b;
};

class Partitioner {
 public:
  virtual ~Partitioner() = default;
  virtual OwnershipMap partition(const Particles& p, const std::vector<Link>& links, const Communicator& comm) = 0;
  virtual bool wants_links() const = 0;
};

// column: the METIS column edge (at least the list cutoff, so that contacts join neighbours).
std::unique_ptr<Partitioner> make_partitioner(const config::ParallelSpec& spec, const Box& box, double column);

// Owned particles on the busiest rank over the mean (1 = perfect balance). Collective.
double imbalance(std::size_t n_owned, const Communicator& comm);

// Px x Py for `ranks`, with the least cut area: Px cut planes of H lz (when Px > 1; x is
// periodic) and Py - 1 of lx lz, for a layer of height `height`.
std::array<int, 2> choose_grid(int ranks, double lx, double height);

// Py - 1 heights that split the particles of all ranks into Py equal counts. Collective.
std::vector<double> balanced_cuts(const Particles& p, int py, const Communicator& comm);

// Lowest and highest owned particle height over all ranks.
std::array<double, 2> height_range(const Particles& p, const Communicator& comm);

}  // namespace bagnold::parallel
