// SPDX-License-Identifier: MIT
#include "bagnold/parallel/ownership.hpp"

#include <algorithm>
#include <cmath>

namespace bagnold::parallel {

OwnershipMap OwnershipMap::single(double lx) {
  OwnershipMap map;
  map.lx = lx;
  map.owner = {0};
  return map;
}

int OwnershipMap::column_of(double x) const {
  return std::clamp(static_cast<int>(std::floor(x / column_width())), 0, nx - 1);
}

int OwnershipMap::row_of(double y) const {
  return static_cast<int>(std::upper_bound(y_edges.begin(), y_edges.end(), y) - y_edges.begin());
}

int OwnershipMap::rank_of(const Vec3& r) const {
  const double x = r.x - lx * std::floor(r.x / lx);  // as Box::wrap
  return rank_at(column_of(x), row_of(r.y));
}

}  // namespace bagnold::parallel
