// SPDX-License-Identifier: MIT
// The grid partitioner, the balance measure and the factory.
#include "bagnold/parallel/partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "metis_partitioner.hpp"

namespace bagnold::parallel {

namespace {

// Height bins of the histogram the cuts are read from: a cut falls within 1/4096 of the layer
// of its quantile, far finer than one particle's share of a rank.
constexpr int kHistogramBins = 4096;

class GridPartitioner final : public Partitioner {
 public:
  GridPartitioner(std::array<std::int64_t, 2> grid, double lx)
      : px_(static_cast<int>(grid[0])), py_(static_cast<int>(grid[1])), lx_(lx) {}

  bool wants_links() const override { return false; }

  OwnershipMap partition(const Particles& p, const std::vector<Link>&, const Communicator& comm) override {
    if (px_ <= 0 || py_ <= 0) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t i = 0; i < p.n_owned; ++i) {
        lo = std::min(lo, p.position[i].y);
        hi = std::max(hi, p.position[i].y);
      }
      const auto [px, py] = choose_grid(comm.size(), lx_, comm.max(hi) - comm.min(lo));
      px_ = px;
      py_ = py;
    }
    if (px_ * py_ != comm.size())
      throw std::invalid_argument("parallel.grid = [" + std::to_string(px_) + ", " + std::to_string(py_) +
                                  "] needs " + std::to_string(px_ * py_) + " ranks, the run has " +
                                  std::to_string(comm.size()));
    OwnershipMap map;
    map.lx = lx_;
    map.nx = px_;
    map.y_edges = balanced_cuts(p, py_, comm);
    map.owner.resize(static_cast<std::size_t>(px_) * py_);
    for (std::size_t k = 0; k < map.owner.size(); ++k) map.owner[k] = static_cast<int>(k);
    return map;
  }

 private:
  int px_, py_;
  double lx_;
};

}  // namespace

std::array<int, 2> choose_grid(int ranks, double lx, double height) {
  std::array<int, 2> best{1, ranks};
  double best_area = std::numeric_limits<double>::infinity();
  for (int px = 1; px <= ranks; ++px) {
    if (ranks % px) continue;
    const int py = ranks / px;
    const double area = (px > 1 ? px * height : 0.0) + (py - 1) * lx;  // per unit lz
    if (area < best_area) {
      best_area = area;
      best = {px, py};
    }
  }
  return best;
}

std::array<double, 2> height_range(const Particles& p, const Communicator& comm) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    lo = std::min(lo, p.position[i].y);
    hi = std::max(hi, p.position[i].y);
  }
  return {comm.min(lo), comm.max(hi)};
}

std::vector<double> balanced_cuts(const Particles& p, int py, const Communicator& comm) {
  if (py <= 1) return {};
  const auto [lo, hi] = height_range(p, comm);
  const double width = std::max(hi - lo, 1e-12) / kHistogramBins;
  std::vector<double> count(kHistogramBins, 0.0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const int b = std::clamp(static_cast<int>((p.position[i].y - lo) / width), 0, kHistogramBins - 1);
    count[b] += 1.0;
  }
  comm.sum(count);
  double total = 0.0;
  for (double c : count) total += c;
  std::vector<double> cuts;
  double below = 0.0;
  int b = 0;
  for (int k = 1; k < py; ++k) {
    const double target = total * k / py;
    while (b < kHistogramBins - 1 && below + count[b] < target) below += count[b++];
    // Linear within the bin: the particles of a bin are spread over its height.
    const double fraction = count[b] > 0.0 ? std::clamp((target - below) / count[b], 0.0, 1.0) : 0.0;
    cuts.push_back(lo + (b + fraction) * width);
  }
  return cuts;
}

double imbalance(std::size_t n_owned, const Communicator& comm) {
  const auto n = static_cast<double>(n_owned);
  const double total = comm.sum(n);
  return total > 0.0 ? comm.max(n) / (total / comm.size()) : 1.0;
}

std::unique_ptr<Partitioner> make_partitioner(const config::ParallelSpec& spec, const Box& box, double column) {
  if (spec.partitioner == config::Partitioner::metis) return make_metis_partitioner(box.lx, column);
  return std::make_unique<GridPartitioner>(spec.grid, box.lx);
}

}  // namespace bagnold::parallel
