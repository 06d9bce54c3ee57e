// SPDX-License-Identifier: MIT
// A larger chute from a developed small one: the state repeated nx times along x and nz times
// along z, so that a run at the paper's size (8000 spheres on 20 d x 10 d) starts from a
// developed 2000-sphere flow on 10 d x 5 d instead of from a pour (finite-size studies).
#pragma once

#include <cstdint>

#include "bagnold/dem/state.hpp"

namespace bagnold::setup {

// Copy (ix, iz) of owned particle i is at r_i + (ix lx, 0, iz lz) with id id_i + (ix + nx iz)
// id_stride (id_stride above every id of the state, on every rank); the box grows to nx lx by
// nz lz. Copies other than (0, 0) get velocities perturbed by `kick` sqrt(g d) per component
// (seeded: the same on every rank for the same particle), so that the copies, exact images of
// one another otherwise, part by chaos. The contact history is dropped (tangential springs start
// from zero): a contact's partner may lie in another copy, which only its position tells.
void tile(dem::State& state, int nx, int nz, std::uint64_t id_stride, double kick, std::uint64_t seed);

}  // namespace bagnold::setup
