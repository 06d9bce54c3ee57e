// SPDX-License-Identifier: MIT
// Cell binning of owned and ghost particles into cubes no smaller than the list cutoff, so that
// every pair within the cutoff lies in the same or an adjacent cell. Periodicity is not handled
// here: periodic partners are present as ghost images.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "bagnold/core/vec3.hpp"

namespace bagnold::neighbor {

class CellGrid {
 public:
  // Bins positions[0, n) into cells of edge >= min_cell.
  void build(const std::vector<Vec3>& positions, std::size_t n, double min_cell);

  std::array<int, 3> dims() const { return dims_; }
  int cell_of(const Vec3& r) const;
  std::array<int, 3> coords_of(const Vec3& r) const;
  // Cells run with the axis of fewest cells fastest and that of most (the chute's height) slowest:
  // members() then keep a particle's partners within the fewest particles of it in memory (a
  // window of the two faster axes' cells: 8 x 16 on the 8000-sphere chute, not 16 x 30).
  int index(int cx, int cy, int cz) const {
    const int c[3] = {cx, cy, cz};
    return (c[axis_[2]] * dims_[axis_[1]] + c[axis_[1]]) * dims_[axis_[0]] + c[axis_[0]];
  }
  // The axes from fastest to slowest: cells that differ only along axes()[0] are consecutive, so
  // a run of them holds one consecutive range of members().
  const std::array<int, 3>& axes() const { return axis_; }
  // The most particles any cell holds.
  std::uint32_t fullest() const { return fullest_; }
  // Particles of cell c: members()[begin(c) .. begin(c+1)).
  std::uint32_t begin(int c) const { return start_[c]; }
  const std::vector<std::uint32_t>& members() const { return members_; }

 private:
  Vec3 lo_;
  Vec3 inv_edge_;
  std::array<int, 3> dims_{1, 1, 1};
  std::array<int, 3> axis_{0, 1, 2};  // fastest to slowest
  std::vector<std::uint32_t> start_;    // size cells + 1
  std::vector<std::uint32_t> members_;  // particle indices sorted by cell
  std::uint32_t fullest_ = 0;
};

}  // namespace bagnold::neighbor
