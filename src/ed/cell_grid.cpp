// SPDX-License-Identifier: MIT
#include "bagnold/ed/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::ed {

namespace {

// Upper bound on the number of points at mutual distance ≥ s inside a cube of side w. Cut into k³
// sub-cubes whose diagonal √3 w/k is below s, the cube holds at most one point per sub-cube (8 for the
// usual w ≈ σ, so that a cell fills one cache line); otherwise balls of radius s/2 around the points
// are disjoint and lie inside the cube of side w + s. The margin covers contacts closer than s by
// round-off.
int max_members(double w, double s) {
  for (int k = 2; k <= 3; ++k)
    if (std::sqrt(3.0) * w / k < s * (1.0 - 1e-6)) return k * k * k;
  const double bound = std::pow(w + s, 3) / (std::numbers::pi / 6.0 * s * s * s);
  return static_cast<int>(std::min(bound, 1e6)) + 1;
}

}  // namespace

CellGrid::CellGrid(double length, double min_width, double min_distance, std::size_t particles)
    : n_(static_cast<int>(std::floor(length / min_width))), length_(length) {
  if (n_ < 4)
    throw std::invalid_argument("event-driven box of side " + std::to_string(length) +
                                " holds fewer than 4 cells of width " + std::to_string(min_width) +
                                " per side; use more particles or a lower volume fraction");
  nx_ = n_ + 2 * kGhosts;
  width_ = length / n_;
  capacity_ = max_members(width_, min_distance);
  stride_ = std::max(capacity_ + 1, 1 + kCopyWidth + 15) / 16 * 16;
  constexpr std::size_t line = 64 / sizeof(std::int32_t);  // blocks start on cache lines
  slots_.assign(static_cast<std::size_t>(cell_count()) * stride_ + line, 0);
  first_ = (line - reinterpret_cast<std::uintptr_t>(slots_.data()) / sizeof(std::int32_t) % line) % line;
  slot_of_.assign(particles, -1);
  int k = 0;
  std::array<int, 6> on_face{};
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int offset = (dx + nx_ * (dy + n_ * dz)) * stride_;
        stencil_[k++] = offset;
        const std::array<int, 3> d{dx, dy, dz};
        for (int axis = 0; axis < 3; ++axis)
          if (d[axis] != 0) {
            const int face = 2 * axis + (d[axis] > 0 ? 1 : 0);
            face_stencils_[face][on_face[face]++] = offset;
          }
      }
  const auto offset_of = [&](int dx, int dy, int dz) { return (dx + nx_ * (dy + n_ * dz)) * stride_; };
  const auto near = [](int dx, int dy, int dz) {
    return std::abs(dx) <= 1 && std::abs(dy) <= 1 && std::abs(dz) <= 1;
  };
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        PairStencil& p = pair_stencils_[(dx + 1) + 3 * ((dy + 1) + 3 * (dz + 1))];
        std::vector<int> first_only, shared, second_only;
        for (int ez = -1; ez <= 1; ++ez)
          for (int ey = -1; ey <= 1; ++ey)
            for (int ex = -1; ex <= 1; ++ex) {
              (near(ex - dx, ey - dy, ez - dz) ? shared : first_only).push_back(offset_of(ex, ey, ez));
              if (!near(dx + ex, dy + ey, dz + ez)) second_only.push_back(offset_of(dx + ex, dy + ey, dz + ez));
            }
        p.first_only = static_cast<int>(first_only.size());
        p.shared = static_cast<int>(shared.size());
        p.second_only = static_cast<int>(second_only.size());
        auto out = p.offsets.begin();
        for (const auto* part : {&first_only, &shared, &second_only})
          out = std::copy(part->begin(), part->end(), out);
      }
}

int CellGrid::cell_of(const Vec3& r) const {
  auto column = [&](double x) { return std::clamp(static_cast<int>(x / width_), 0, n_ - 1); };
  return index(column(r.x), column(r.y), column(r.z));
}

template <typename Op>
void CellGrid::for_each_copy(int cell, Op op) {
  const auto [cx, cy, cz] = coords(cell);
  // The images of column c in [−kGhosts, n + kGhosts): c itself, c + n, c − n.
  const auto images = [&](int c, int* out) {
    int count = 0;
    for (const int image : {c, c + n_, c - n_})
      if (image >= -kGhosts && image < n_ + kGhosts) out[count++] = image;
    return count;
  };
  int xs[3], zs[3];
  const int nx = images(cx, xs), nz = images(cz, zs);
  for (int a = 0; a < nz; ++a)
    for (int b = 0; b < nx; ++b) op(&slots_[first_ + static_cast<std::size_t>(index(xs[b], cy, zs[a])) * stride_]);
}

void CellGrid::insert(int cell, std::int32_t particle) {
  const std::int32_t count = block(cell)[0];
  if (count == capacity_)
    throw std::logic_error("ed cell " + std::to_string(cell) + " is over its geometric capacity");
  for_each_copy(cell, [&](std::int32_t* b) {
    b[1 + count] = particle;
    b[0] = count + 1;
  });
  slot_of_[particle] = count;
}

void CellGrid::remove(int cell, std::int32_t particle) {
  const std::int32_t* real = block(cell);
  const std::int32_t slot = slot_of_[particle];
  const std::int32_t count = real[0];
  const std::int32_t last = real[count];
  for_each_copy(cell, [&](std::int32_t* b) {
    b[1 + slot] = last;
    b[0] = count - 1;
  });
  slot_of_[last] = slot;
  slot_of_[particle] = -1;
}

void CellGrid::clear() {
  std::fill(slots_.begin(), slots_.end(), 0);
  std::fill(slot_of_.begin(), slot_of_.end(), -1);
}

}  // namespace bagnold::ed
