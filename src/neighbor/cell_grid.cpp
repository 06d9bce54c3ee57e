// SPDX-License-Identifier: MIT
#include "bagnold/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace bagnold::neighbor {

void CellGrid::build(const std::vector<Vec3>& positions, std::size_t n, double min_cell) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& r = positions[i];
    lo = {std::min(lo.x, r.x), std::min(lo.y, r.y), std::min(lo.z, r.z)};
    hi = {std::max(hi.x, r.x), std::max(hi.y, r.y), std::max(hi.z, r.z)};
  }
  if (n == 0) lo = hi = {};
  lo_ = lo;
  double inv[3];
  for (int k = 0; k < 3; ++k) {
    const double extent = hi[k] - lo[k];
    dims_[k] = std::max(1, static_cast<int>(std::floor(extent / min_cell)));
    inv[k] = extent > 0.0 ? dims_[k] / extent : 0.0;
  }
  inv_edge_ = {inv[0], inv[1], inv[2]};
  axis_ = {0, 1, 2};
  std::stable_sort(axis_.begin(), axis_.end(), [&](int a, int b) { return dims_[a] < dims_[b]; });

  const int n_cells = dims_[0] * dims_[1] * dims_[2];
  start_.assign(n_cells + 1, 0);
  std::vector<int> cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(positions[i]);
    ++start_[cell[i] + 1];
  }
  fullest_ = *std::max_element(start_.begin(), start_.end());
  for (int c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
  members_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) members_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<int, 3> CellGrid::coords_of(const Vec3& r) const {
  const Vec3 s = r - lo_;
  return {std::clamp(static_cast<int>(s.x * inv_edge_.x), 0, dims_[0] - 1),
          std::clamp(static_cast<int>(s.y * inv_edge_.y), 0, dims_[1] - 1),
          std::clamp(static_cast<int>(s.z * inv_edge_.z), 0, dims_[2] - 1)};
}

int CellGrid::cell_of(const Vec3& r) const {
  const auto c = coords_of(r);
  return index(c[0], c[1], c[2]);
}

}  // namespace bagnold::neighbor
