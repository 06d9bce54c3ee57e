// SPDX-License-Identifier: MIT
// Cell lists: the geometric capacity, raw x indices of sliding windows, and the fixed stencils of
// interior cells (all neighbours, those beyond one face) against the general neighbour windows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "bagnold/ed/cell_grid.hpp"

using namespace bagnold;
using namespace bagnold::ed;

// Random sequential addition at mutual distance ≥ s inside one cell fills it far beyond a random
// packing's density; it must never exceed the capacity, and the 8 corners of a cube of side s fit.
TEST(CellGrid, CapacityBoundsEveryPointSetOfACell) {
  for (const double length : {4.0, 4.9, 5.0, 6.3, 10.0, 16.12}) {
    const CellGrid grid(length, 1.0, 1.0, 10);
    const double w = grid.width();
    EXPECT_GE(grid.capacity(), 8) << length;
    if (w < 2.0 / std::sqrt(3.0)) {
      EXPECT_EQ(grid.capacity(), 8) << length;
    }
    std::mt19937_64 rng(static_cast<std::uint64_t>(length * 100));
    std::uniform_real_distribution<double> u(0.0, w);
    int most = 0;
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<Vec3> points;
      for (int attempt = 0; attempt < 4000; ++attempt) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        if (std::all_of(points.begin(), points.end(), [&](const Vec3& q) { return norm2(p - q) >= 1.0; }))
          points.push_back(p);
      }
      most = std::max(most, static_cast<int>(points.size()));
    }
    EXPECT_LE(most, grid.capacity()) << length;
  }
}

TEST(CellGrid, WrapXCoversEveryRawIndexOfAWindow) {
  for (const int n : {4, 5, 9}) {
    for (int raw = -n - 1; raw <= 2 * n; ++raw) {
      int cx = raw;
      while (cx < 0) cx += n;
      while (cx >= n) cx -= n;
      EXPECT_EQ(wrap_x(raw, n), cx) << raw;
    }
    for (int cx = 0; cx < n; ++cx)
      for (int f = 0; f < n; ++f)
        for (const CellWindow& w : neighbour_windows(cx, 0, 0, n, true, f)) {
          EXPECT_GE(w.x_lo, -n - 1);
          EXPECT_LE(w.x_hi, 2 * n);
        }
  }
}

TEST(CellGrid, InteriorStencilIsTheNeighbourWindows) {
  const CellGrid grid(7.5, 1.0, 1.0, 10);
  const int n = grid.cells_per_side();
  for (int cz = 0; cz < n; ++cz)
    for (int cy = 0; cy < n; ++cy)
      for (int cx = 0; cx < n; ++cx) {
        if (!grid.interior(cx, cy, cz)) continue;
        std::multiset<const std::int32_t*> from_windows, from_stencil;
        for (const CellWindow& w : neighbour_windows(cx, cy, cz, n, true, 3)) {
          for (int raw = w.x_lo; raw <= w.x_hi; ++raw) {
            EXPECT_EQ(wrap_x(raw, n), raw);
            from_windows.insert(grid.block(grid.index(raw, w.cy, w.cz)));
          }
        }
        const std::int32_t* centre = grid.block(grid.index(cx, cy, cz));
        for (const int offset : grid.stencil()) from_stencil.insert(centre + offset);
        ASSERT_EQ(from_windows, from_stencil);
        // Entering through a face: the cells the engine's crossing rescans (the far column of every
        // window for x, the far row or plane of windows for y and z).
        const auto windows = neighbour_windows(cx, cy, cz, n, true, 3);
        for (int face = 0; face < 6; ++face) {
          const int axis = face / 2, lead = face % 2 == 1 ? 1 : -1;
          std::multiset<const std::int32_t*> from_face_windows, from_face_stencil;
          for (int index = 0; index < 9; ++index) {
            const CellWindow& w = windows[index];
            const bool far = axis == 0 || (axis == 1 ? index / 3 : index % 3) - 1 == lead;
            for (int raw = w.x_lo; raw <= w.x_hi && far; ++raw)
              if (axis != 0 || raw == (lead > 0 ? w.x_hi : w.x_lo))
                from_face_windows.insert(grid.block(grid.index(wrap_x(raw, n), w.cy, w.cz)));
          }
          for (const int offset : grid.face_stencil(face)) from_face_stencil.insert(centre + offset);
          ASSERT_EQ(from_face_windows, from_face_stencil) << face;
        }
      }
}

// The scan after a collision: for every pair of interior cells a and b = a + d, the pair stencil
// lists each cell of the union of their blocks once, a's block first and b's last, with the shared
// cells in the middle.
TEST(CellGrid, PairStencilIsTheUnionOfBothBlocks) {
  const CellGrid grid(7.5, 1.0, 1.0, 10);
  const std::int32_t* a = grid.block(grid.index(3, 3, 3));
  std::multiset<const std::int32_t*> block_a;
  for (const int offset : grid.stencil()) block_a.insert(a + offset);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const std::int32_t* b = grid.block(grid.index(3 + dx, 3 + dy, 3 + dz));
        std::multiset<const std::int32_t*> block_b, both;
        for (const int offset : grid.stencil()) block_b.insert(b + offset);
        both = block_a;
        for (const auto* cell : block_b)
          if (!block_a.contains(cell)) both.insert(cell);
        const CellGrid::PairStencil& s = grid.pair_stencil(dx, dy, dz);
        const int all = s.first_only + s.shared + s.second_only;
        std::multiset<const std::int32_t*> listed, listed_a, listed_b;
        for (int k = 0; k < all; ++k) {
          listed.insert(a + s.offsets[k]);
          if (k < s.first_only + s.shared) listed_a.insert(a + s.offsets[k]);
          if (k >= s.first_only) listed_b.insert(a + s.offsets[k]);
        }
        EXPECT_EQ(listed, both);
        EXPECT_EQ(listed_a, block_a);
        EXPECT_EQ(listed_b, block_b);
      }
}

// Ghost cells: after inserts and removals, the fixed stencil of every cell off the y faces reads the
// same members as its neighbour windows, through the x and z faces included, and a pair stencil of
// two such cells adjacent through a periodic face reads those of both blocks.
TEST(CellGrid, GhostsMirrorTheirCells) {
  CellGrid grid(6.2, 1.0, 1.0, 400);
  const int n = grid.cells_per_side();
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> column(0, n - 1);
  std::vector<int> cell_of(400);
  for (std::int32_t p = 0; p < 400; ++p) {
    cell_of[p] = grid.index(column(rng), column(rng), column(rng));
    if (grid.members(cell_of[p]).size() < 4) grid.insert(cell_of[p], p);
    else cell_of[p] = -1;
  }
  for (std::int32_t p = 0; p < 400; p += 3)
    if (cell_of[p] >= 0) grid.remove(cell_of[p], p);
  const auto members_at = [&](const std::int32_t* block, std::multiset<std::int32_t>& out) {
    for (int k = 1; k <= block[0]; ++k) out.insert(block[k]);
  };
  const auto window_members = [&](int cx, int cy, int cz) {
    std::multiset<std::int32_t> out;
    for (const CellWindow& w : neighbour_windows(cx, cy, cz, n, false, 0))
      for (int raw = w.x_lo; raw <= w.x_hi; ++raw) members_at(grid.block(grid.index(wrap_x(raw, n), w.cy, w.cz)), out);
    return out;
  };
  for (int cz = 0; cz < n; ++cz)
    for (int cy = 1; cy < n - 1; ++cy)
      for (int cx = 0; cx < n; ++cx) {
        ASSERT_TRUE(grid.ghosted(cy));
        const std::int32_t* centre = grid.block(grid.index(cx, cy, cz));
        std::multiset<std::int32_t> from_stencil;
        for (const int offset : grid.stencil()) members_at(centre + offset, from_stencil);
        ASSERT_EQ(from_stencil, window_members(cx, cy, cz)) << cx << " " << cy << " " << cz;
      }
  // Cell (0, 1, n − 1) and its neighbour (n − 1, 2, 0) through the x and z faces: d = (−1, 1, 1).
  const CellGrid::PairStencil& s = grid.pair_stencil(-1, 1, 1);
  const std::int32_t* a = grid.block(grid.index(0, 1, n - 1));
  std::multiset<std::int32_t> listed_a, listed_b;
  for (int k = 0; k < s.first_only + s.shared + s.second_only; ++k) {
    if (k < s.first_only + s.shared) members_at(a + s.offsets[k], listed_a);
    if (k >= s.first_only) members_at(a + s.offsets[k], listed_b);
  }
  EXPECT_EQ(listed_a, window_members(0, 1, n - 1));
  EXPECT_EQ(listed_b, window_members(n - 1, 2, 0));
}
