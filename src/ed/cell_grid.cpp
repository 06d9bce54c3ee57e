// SPDX-License-Identifier: MIT
#include "bagnold/ed/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace bagnold::ed {

namespace {

// Upper bound on the number of points at mutual distance ≥ s inside a cube of side w: their balls of
// radius s/2 are disjoint and lie inside the cube of side w + s.
int max_members(double w, double s) {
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
  width_ = length / n_;
  const int members = max_members(width_, min_distance);
  stride_ = (members + 1 + 15) / 16 * 16;
  slots_.assign(static_cast<std::size_t>(n_) * n_ * n_ * stride_ + kGatherWidth, 0);
  slot_of_.assign(particles, -1);
}

int CellGrid::cell_of(const Vec3& r) const {
  auto column = [&](double x) { return std::clamp(static_cast<int>(x / width_), 0, n_ - 1); };
  return index(column(r.x), column(r.y), column(r.z));
}

void CellGrid::insert(int cell, std::int32_t particle) {
  std::int32_t* block = &slots_[static_cast<std::size_t>(cell) * stride_];
  if (block[0] == stride_ - 1)
    throw std::logic_error("ed cell " + std::to_string(cell) + " is over its geometric capacity");
  block[1 + block[0]] = particle;
  slot_of_[particle] = block[0]++;
}

void CellGrid::remove(int cell, std::int32_t particle) {
  std::int32_t* block = &slots_[static_cast<std::size_t>(cell) * stride_];
  const std::int32_t slot = slot_of_[particle];
  const std::int32_t last = block[block[0]];
  block[1 + slot] = last;
  slot_of_[last] = slot;
  --block[0];
  slot_of_[particle] = -1;
}

void CellGrid::clear() {
  for (std::size_t c = 0; c + kGatherWidth < slots_.size(); c += stride_) slots_[c] = 0;
  std::fill(slot_of_.begin(), slot_of_.end(), -1);
}

}  // namespace bagnold::ed
