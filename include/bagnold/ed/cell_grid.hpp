// SPDX-License-Identifier: MIT
// Cell lists of the event-driven engine: n³ cubic cells of width w ≥ σ tiling the periodic box, x
// fastest. A cell keeps its members in a fixed block of slots (count first), one cache line for
// w < 2σ/√3, so a neighbour scan reads one line per cell and moving a particle between cells is O(1).
//
// Ghost cells. The blocks are laid out on a grid padded by two layers of ghost cells beyond the x and
// z faces (the plain periodic ones), each ghost holding the same members as the cell it images; a
// cell is named by its block's index in that padded grid. A cell off the y faces (ghosted()) thus
// has its 27 neighbours, and those of any cell next to it, at fixed distances in memory as an
// interior cell does; the members read through a ghost lie in a periodic image, which the scan
// resolves (contact_scan.hpp). The y faces slide (Lees–Edwards) and have no ghosts.
//
// Neighbour windows. A partner of a particle in cell (cx, cy, cz) lies in one of nine rows of cells,
// one per (dy, dz) ∈ {−1, 0, 1}², each a run of consecutive x cells called a window. Inside the box
// a window is cells cx−1 … cx+1. A row across the sliding y faces belongs to the image box, displaced
// by ±δ' (lees_edwards.hpp), so its cells do not line up with ours: with f = floor(δ'/w) the window of
// a top-row cell in the image above is cx−2−f … cx+1−f, and that of a bottom-row cell in the image
// below is cx−1+f … cx+2+f (four cells cover the three-cell span at any sub-cell offset; the two rules
// are each other's mirror, so adjacency stays symmetric). Window x indices are raw: outside [0, n)
// they name a periodic x image, resolved by wrap_x().
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "bagnold/core/vec3.hpp"

namespace bagnold::ed {

struct CellWindow {
  int cy = 0, cz = 0;      // row and plane of the cells, inside [0, n)
  int x_lo = 0, x_hi = 0;  // raw x indices, inclusive
};

// Index of a window in the array below: (dy + 1) * 3 + (dz + 1).
inline std::array<CellWindow, 9> neighbour_windows(int cx, int cy, int cz, int n, bool sliding,
                                                   int offset) {
  std::array<CellWindow, 9> windows;
  for (int dy = -1; dy <= 1; ++dy) {
    CellWindow row{cy + dy, 0, cx - 1, cx + 1};
    if (row.cy == n) {
      row.cy = 0;
      if (sliding) row.x_lo = cx - 2 - offset, row.x_hi = cx + 1 - offset;
    } else if (row.cy < 0) {
      row.cy = n - 1;
      if (sliding) row.x_lo = cx - 1 + offset, row.x_hi = cx + 2 + offset;
    }
    for (int dz = -1; dz <= 1; ++dz) {
      CellWindow w = row;
      w.cz = cz + dz;
      if (w.cz == n) w.cz = 0;
      if (w.cz < 0) w.cz = n - 1;
      windows[(dy + 1) * 3 + (dz + 1)] = w;
    }
  }
  return windows;
}

// The cell column in [0, n) of a raw x index. Raw indices lie in [−n − 1, 2n]: windows reach
// cx − 2 − f and cx + 2 + f with f < n (see above).
inline int wrap_x(int raw, int n) {
  const int image = (raw >= n) + (raw >= 2 * n) - (raw < 0) - (raw < -n);
  return raw - image * n;
}

class CellGrid {
 public:
  // Cells at least min_width wide; members of a cell are at least min_distance apart, which bounds
  // how many a cell can hold.
  CellGrid(double length, double min_width, double min_distance, std::size_t particles);

  int cells_per_side() const { return n_; }
  int cell_count() const { return nx_ * n_ * nx_; }  // cell names are in [0, cell_count()), ghosts included
  double width() const { return width_; }
  double length() const { return length_; }
  int capacity() const { return capacity_; }

  // The cell at (cx, cy, cz), cy in [0, n), cx and cz in [−2, n + 2) (ghosts outside [0, n)).
  int index(int cx, int cy, int cz) const { return cx + kGhosts + nx_ * (cy + n_ * (cz + kGhosts)); }
  std::array<int, 3> coords(int cell) const {
    return {cell % nx_ - kGhosts, (cell / nx_) % n_, cell / (nx_ * n_) - kGhosts};
  }
  // Cell of a position already wrapped into [0, L)³ (clamped against round-off at L).
  int cell_of(const Vec3& r) const;

  // A particle's place among its cell's members (−1: in none).
  std::int32_t slot_of(std::int32_t particle) const { return slot_of_[particle]; }
  std::span<const std::int32_t> members(int cell) const {
    const std::int32_t* b = block(cell);
    return {b + 1, static_cast<std::size_t>(b[0])};
  }
  // The cell's block: b[0] members follow in b[1], b[2], …; b[1] … b[kCopyWidth] may always be read
  // (fixed-width copies, whatever the count).
  static constexpr int kCopyWidth = 4;
  int stride() const { return stride_; }  // block(c + 1) = block(c) + stride()
  // A cell off the y faces has the 27 neighbours of its 3 × 3 × 3 block at fixed distances in memory:
  // block(c) + stencil()[k], ghosts among them unless the cell is off every face (interior).
  bool ghosted(int cy) const { return cy > 0 && cy < n_ - 1; }
  bool interior(int cx, int cy, int cz) const {
    return cx > 0 && cy > 0 && cz > 0 && cx < n_ - 1 && cy < n_ - 1 && cz < n_ - 1;
  }
  const std::array<int, 27>& stencil() const { return stencil_; }
  // Its 9 neighbours on one side (face = 2 × axis + 1 towards +, 2 × axis towards −): those that
  // become neighbours when a particle enters it through the opposite face.
  const std::array<int, 9>& face_stencil(int face) const { return face_stencils_[face]; }
  // Two ghosted cells a and b = a + d, d ∈ {−1, 0, 1}³ (the cells of two spheres in contact): the
  // union of their 27-cell blocks as offsets from block(a), ordered as the cells only a neighbours,
  // the shared ones, the ones only b neighbours. A scan of the union serves both spheres: a's block
  // is offsets [0, first_only + shared), b's is [first_only, first_only + shared + second_only).
  struct PairStencil {
    std::array<int, 27 + 19> offsets;
    int first_only = 0, shared = 0, second_only = 0;
  };
  const PairStencil& pair_stencil(int dx, int dy, int dz) const {
    return pair_stencils_[(dx + 1) + 3 * ((dy + 1) + 3 * (dz + 1))];
  }
  const std::int32_t* block(int cell) const {
    return &slots_[first_ + static_cast<std::size_t>(cell) * stride_];
  }
  // A cell in the box and its ghosts alike.
  void insert(int cell, std::int32_t particle);
  void remove(int cell, std::int32_t particle);
  void clear();

 private:
  static constexpr int kGhosts = 2;  // layers: the blocks of two adjacent cells reach two cells out
  // The block of a cell in the box and those of its ghosts: two images at most per axis (n ≥ 4).
  template <typename Op>
  void for_each_copy(int cell, Op op);

  int n_;
  int nx_;  // n + 2 kGhosts: the padded extent in x and in z
  double width_, length_;
  int capacity_;                        // most members a cell can hold (geometry)
  int stride_;                          // slots per cell, the first holds the count
  std::vector<std::int32_t> slots_;     // cell_count() blocks of stride_, from first_
  std::size_t first_ = 0;               // the first block starts on a cache line
  std::array<int, 27> stencil_;
  std::array<std::array<int, 9>, 6> face_stencils_;
  std::array<PairStencil, 27> pair_stencils_;
  std::vector<std::int32_t> slot_of_;   // per particle: its slot within its cell's block
};

}  // namespace bagnold::ed
