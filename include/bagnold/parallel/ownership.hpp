// SPDX-License-Identifier: MIT
// The ownership map: which rank owns each column of the chute. It is the only input of the
// exchange code (communicator.hpp): migration sends a particle to the owner of the column holding
// it, and a particle becomes a ghost on every rank owning a column within the halo width of it.
//
// Glossary
//   column  a box in x-y, of full height in z (z is never cut): lx / nx wide in x, and in y the
//           row between two consecutive edges. The lowest row extends to -infinity, the highest
//           to +infinity, so every particle has a column however high it saltates.
//   row     the y-interval between edges; rows may be of unequal height (the grid partitioner
//           puts its cut planes where the particle counts balance).
//
// x is periodic: a position is wrapped into [0, lx) before it is looked up.
#pragma once

#include <cstdint>
#include <vector>

#include "bagnold/core/vec3.hpp"

namespace bagnold::parallel {

struct OwnershipMap {
  double lx = 1.0;
  int nx = 1;                   // columns across x
  std::vector<double> y_edges;  // interior row edges, ascending: rows = y_edges.size() + 1
  std::vector<int> owner;       // rank of column (row, col) at owner[row * nx + col]

  // One rank owns everything: one column, one row.
  static OwnershipMap single(double lx);

  int rows() const { return static_cast<int>(y_edges.size()) + 1; }
  double column_width() const { return lx / nx; }
  // The column index of x in [0, lx] (no wrapping; lx itself counts as the last column).
  int column_of(double x) const;
  int row_of(double y) const;
  int rank_at(int col, int row) const { return owner[static_cast<std::size_t>(row) * nx + col]; }
  // The owner of the column holding r (x wrapped).
  int rank_of(const Vec3& r) const;
  bool operator==(const OwnershipMap&) const = default;
};

}  // namespace bagnold::parallel
