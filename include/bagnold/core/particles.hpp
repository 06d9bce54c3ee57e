// SPDX-License-Identifier: MIT
// Particle storage, structure of arrays. Owned particles occupy [0, n_owned), ghosts (periodic
// images and, under MPI, copies of other ranks' particles) follow in [n_owned, size()).
// Every particle carries a 64-bit global id; ghosts also remember the local index of the
// particle they image (`ghost_source`) so forces on them can be folded back (reverse accumulation).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bagnold/core/vec3.hpp"

namespace bagnold {

// Monodisperse spheres in the paper's units: d = m = 1, I = m d^2 / 10.
inline constexpr double kDiameter = 1.0;
inline constexpr double kMass = 1.0;
inline constexpr double kInertia = kMass * kDiameter * kDiameter / 10.0;

struct Particles {
  std::vector<std::uint64_t> id;
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> spin;    // angular velocity omega
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  // Half kicks of the step in progress, dt/2 F/m and dt/2 T/I from the forces at its start: the
  // forces at t+dt see the predicted velocity v + dt a, and v - kick is the velocity that moved
  // the particle during the step (what the tangential spring must follow).
  std::vector<Vec3> kick;
  std::vector<Vec3> spin_kick;
  std::vector<std::uint8_t> frozen;  // 1 = base particle, never moves
  std::vector<std::int32_t> ghost_source;  // ghosts: index they image; owned: -1
  std::size_t n_owned = 0;

  std::size_t size() const { return id.size(); }
  std::size_t n_ghost() const { return size() - n_owned; }

  void add_owned(std::uint64_t gid, Vec3 r, Vec3 v = {}, Vec3 w = {}, bool is_frozen = false);
  // Drops every ghost, keeping owned particles in place.
  void clear_ghosts();
  // Appends a ghost: a copy of particle `source` displaced by `shift`.
  void add_ghost(std::size_t source, const Vec3& shift);
  // Keeps the first n_ghost ghosts and drops the rest.
  void resize_ghosts(std::size_t n_ghost);
  void resize_owned(std::size_t n);
};

}  // namespace bagnold
