// SPDX-License-Identifier: MIT
// METIS k-way partition of the x-y column graph. Every rank contributes its particles and
// touching pairs to the weights (one sum across ranks); rank 0 runs METIS, which is sequential
// and deterministic for a fixed seed, and the columns' owners are broadcast from it.
#include <metis.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <stdexcept>

#include "metis_partitioner.hpp"
#include "bagnold/parallel/partition.hpp"

namespace bagnold::parallel {

namespace {

// Allowed load imbalance of the k-way partition (METIS's ubvec); METIS balances the column
// weights to this, the particles follow within a column's worth.
constexpr real_t kMetisTolerance = 1.03f;

class MetisPartitioner final : public Partitioner {
 public:
  MetisPartitioner(double lx, double column) : lx_(lx), column_(column) {}

  bool wants_links() const override { return true; }

  OwnershipMap partition(const Particles& p, const std::vector<Link>& links, const Communicator& comm) override {
    OwnershipMap map = columns(p, comm);
    const int nx = map.nx, ny = map.rows(), n = nx * ny;
    auto vertex = [&](const Vec3& r) {
      const double x = r.x - lx_ * std::floor(r.x / lx_);
      return map.row_of(r.y) * nx + map.column_of(x);
    };
    // [0, n): particles per column; then 4 forward neighbours per column (+x, +y, +x+y, -x+y),
    // which with their reverses make the 8-neighbourhood.
    std::vector<double> weights(5 * static_cast<std::size_t>(n), 0.0);
    for (std::size_t i = 0; i < p.n_owned; ++i) weights[vertex(p.position[i])] += 1.0;
    const int forward[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
    for (const Link& link : links) {
      int a = vertex(link.a), b = vertex(link.b);
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      const int ax = a % nx, ay = a / nx, bx = b % nx, by = b / nx;
      for (int d = 0; d < 4; ++d) {
        if (ay + forward[d][1] == by && (ax + forward[d][0] + nx) % nx == bx) {
          weights[n + 4 * a + d] += 1.0;
          break;
        }
        if (by + forward[d][1] == ay && (bx + forward[d][0] + nx) % nx == ax) {
          weights[n + 4 * b + d] += 1.0;
          break;
        }
      }
    }
    comm.sum(weights);

    map.owner.assign(n, 0);
    if (comm.size() > 1) {
      if (comm.rank() == 0) map.owner = run_metis(map, weights, comm.size());
      comm.broadcast(map.owner, 0);
    }
    return map;
  }

 private:
  // Columns of about column_ on a side over the height the particles occupy now.
  OwnershipMap columns(const Particles& p, const Communicator& comm) const {
    const auto [lo, hi] = height_range(p, comm);
    OwnershipMap map;
    map.lx = lx_;
    map.nx = std::max(1, static_cast<int>(std::floor(lx_ / column_)));
    const int ny = std::max(1, static_cast<int>(std::ceil((hi - lo) / column_)));
    for (int k = 1; k < ny; ++k) map.y_edges.push_back(lo + k * column_);
    return map;
  }

  static std::vector<int> run_metis(const OwnershipMap& map, const std::vector<double>& weights, int parts) {
    const int nx = map.nx, n = nx * map.rows();
    const int forward[4][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
    // Undirected edges, merged where periodic wrapping makes two directions meet (nx <= 2).
    std::map<std::pair<int, int>, idx_t> edges;
    for (int v = 0; v < n; ++v) {
      const int vx = v % nx, vy = v / nx;
      for (int d = 0; d < 4; ++d) {
        const int wy = vy + forward[d][1];
        if (wy >= map.rows()) continue;
        const int w = wy * nx + (vx + forward[d][0] + nx) % nx;
        if (w == v) continue;
        edges[{std::min(v, w), std::max(v, w)}] += 1 + static_cast<idx_t>(weights[n + 4 * v + d]);
      }
    }
    std::vector<std::vector<std::pair<idx_t, idx_t>>> adjacent(n);
    for (const auto& [e, w] : edges) {
      adjacent[e.first].push_back({e.second, w});
      adjacent[e.second].push_back({e.first, w});
    }
    std::vector<idx_t> xadj{0}, adjncy, adjwgt, vwgt(n);
    for (int v = 0; v < n; ++v) {
      vwgt[v] = static_cast<idx_t>(weights[v]);
      for (const auto& [w, weight] : adjacent[v]) {
        adjncy.push_back(w);
        adjwgt.push_back(weight);
      }
      xadj.push_back(static_cast<idx_t>(adjncy.size()));
    }
    idx_t nvtxs = n, ncon = 1, nparts = parts, edgecut = 0;
    real_t ubvec = kMetisTolerance;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;
    std::vector<idx_t> part(n, 0);
    const int status = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                                           adjwgt.data(), &nparts, nullptr, &ubvec, options, &edgecut, part.data());
    if (status != METIS_OK) throw std::runtime_error("parallel: METIS_PartGraphKway failed (" + std::to_string(status) + ")");
    return {part.begin(), part.end()};
  }

  double lx_, column_;
};

}  // namespace

std::unique_ptr<Partitioner> make_metis_partitioner(double lx, double column) {
  return std::make_unique<MetisPartitioner>(lx, column);
}

}  // namespace bagnold::parallel
