// SPDX-License-Identifier: MIT
// A chunk of contacts in structure-of-arrays form: the pair loop gathers each contact's relative
// kinematics into it, evaluates the law over it in SIMD lanes, then scatters the forces. Sized
// to stay in the L1 cache (34 kB with the observer's fields).
#pragma once

#include <cstddef>

#include "bagnold/contact/pair.hpp"

namespace bagnold::dem {

struct ContactChunk {
  static constexpr std::size_t kSize = 96;
  using Lanes = double[3][kSize];

  // In: r_ij, v_i - v_j, w_i + w_j, kick_i - kick_j, spin_kick_i + spin_kick_j, u_t.
  alignas(64) Lanes r, v, w, kick, spin_kick, u;
  // Out: the force on i (A3), the torque on i (= on j), u_t advanced (in u), the overlap.
  alignas(64) Lanes force, torque;
  alignas(64) double overlap[kSize];
  // Out on sampling steps only: the rest of what the observer is told.
  alignas(64) Lanes n, v_t, slip, f_t;
  alignas(64) double distance[kSize], v_n[kSize], f_n[kSize];
  alignas(64) double power_normal[kSize], power_tangential[kSize], power_slip[kSize], sliding[kSize];

  static Vec3 load(const Lanes& a, std::size_t c) { return {a[0][c], a[1][c], a[2][c]}; }
  static void store(Lanes& a, std::size_t c, const Vec3& x) {
    a[0][c] = x.x;
    a[1][c] = x.y;
    a[2][c] = x.z;
  }

  // What the observer of contact c is told.
  contact::PairGeometry geometry(std::size_t c) const {
    contact::PairGeometry g;
    g.n = load(n, c);
    g.distance = distance[c];
    g.overlap = overlap[c];
    g.v_n = v_n[c];
    g.v_t = load(v_t, c);
    g.slip = load(slip, c);
    return g;
  }
  contact::PairForce pair_force(std::size_t c) const {
    contact::PairForce f;
    f.f_n = f_n[c];
    f.f_t = load(f_t, c);
    f.power_normal = power_normal[c];
    f.power_tangential = power_tangential[c];
    f.power_slip = power_slip[c];
    f.sliding = sliding[c] != 0.0;
    return f;
  }
};

}  // namespace bagnold::dem
