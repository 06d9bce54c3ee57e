// SPDX-License-Identifier: MIT
// The pair loop: walks the Verlet list, builds each pair's geometry (A1, A2), lets the law
// evaluate it, and applies the force and torque. The law never sees the list.
//
// Two flat passes over the list's pairs, not loops over each first particle's few partners:
// whether a list entry touches, how many partners a particle has and how many of them it
// touches are all close to coin tosses, and a branch on any of them is mispredicted about as
// often as not. The first pass only measures distances and collects the entries that overlap,
// without such a branch; the second evaluates those contacts, in list order.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

#include "bagnold/contact/laws.hpp"
#include "bagnold/core/particles.hpp"
#include "bagnold/dem/contact_sink.hpp"
#include "bagnold/neighbor/verlet_list.hpp"

namespace bagnold::dem {

struct ContactCounters {
  std::uint64_t new_contacts = 0;  // pairs overlapping now and not at the previous step
  double max_overlap = 0.0;
  std::size_t max_overlap_first = 0, max_overlap_second = 0;
};

// First pass: the entries that overlap now, ascending, into list.overlapping; returns how many.
// A pair that has parted forgets its history here; one that overlaps keeps its touching flag
// for the second pass to tell a new contact.
template <bool kHistory>
std::size_t find_overlapping(const Particles& p, neighbor::VerletList& list) {
  constexpr double d2 = kDiameter * kDiameter;
  const std::size_t n_pairs = list.pairs();
  list.overlapping.resize(n_pairs);
  std::uint32_t* const hit = list.overlapping.data();
  std::uint8_t* const touching = list.touching.data();
  std::size_t n_hit = 0;
  for (std::uint32_t k = 0; k < n_pairs; ++k) {
    const Vec3 r_ij = p.position[list.first[k]] - p.position[list.second[k]];
    // !(>=): a NaN distance counts as a contact, as it always did, so the NaN reaches the forces.
    const std::uint8_t overlap = !(norm2(r_ij) >= d2);
    hit[n_hit] = k;
    n_hit += overlap;
    if constexpr (kHistory) {
      if (touching[k] > overlap) list.u_t[k] = {};  // rare: taken only as a contact ends
    }
    touching[k] &= overlap;
  }
  return n_hit;
}

// Sink is ContactSink* (sampling steps) or std::nullptr_t (every other step: no observer code).
template <class Law, class Sink>
void pair_forces(const Law& law, Particles& p, neighbor::VerletList& list, double dt,
                 ContactCounters& counters, Sink sink) {
  constexpr bool observe = !std::is_same_v<Sink, std::nullptr_t>;
  const std::size_t n_hit = find_overlapping<Law::has_tangential>(p, list);
  Vec3* const force = p.force.data();
  Vec3* const torque = p.torque.data();
  for (std::size_t c = 0; c < n_hit; ++c) {
    const std::uint32_t k = list.overlapping[c];
    const std::uint32_t i = list.first[k], j = list.second[k];
    const Vec3 r_ij = p.position[i] - p.position[j];
    contact::PairGeometry g;
    g.distance = std::sqrt(norm2(r_ij));
    g.n = (1.0 / g.distance) * r_ij;
    g.overlap = kDiameter - g.distance;
    const Vec3 v_rel = p.velocity[i] - p.velocity[j];
    g.v_n = dot(v_rel, g.n);  // A1
    Vec3 dummy_u;
    Vec3& u_t = Law::has_tangential ? list.u_t[k] : dummy_u;
    if constexpr (Law::has_tangential || observe) {
      // A2, with the contact point at the middle of the branch. The paper prints
      // -1/2 r_ij x (w_i + w_j); the surface velocities of the two spheres give
      // +1/2 r_ij x (w_i + w_j) = -1/2 (w_i + w_j) x r_ij (as in Silbert et al. 2001).
      g.v_t = v_rel - g.v_n * g.n + (0.5 * g.distance) * cross(g.n, p.spin[i] + p.spin[j]);
    }
    if constexpr (Law::has_tangential) {
      // The velocities above are predicted for t + dt; the contact points moved with these
      // less the half kicks (engine.hpp), and that displacement is what loads the spring.
      const Vec3 dk = p.kick[i] - p.kick[j];
      const Vec3 moved_t = g.v_t - (dk - dot(dk, g.n) * g.n) -
                           (0.5 * g.distance) * cross(g.n, p.spin_kick[i] + p.spin_kick[j]);
      g.slip = dt * moved_t;
    }
    const contact::PairForce f = law.evaluate(g, u_t, dt);
    const Vec3 f_total = f.f_n * g.n + f.f_t;  // A3
    force[i] += f_total;
    force[j] -= f_total;
    if constexpr (Law::has_tangential) {
      const Vec3 t = (-0.5 * g.distance) * cross(g.n, f.f_t);
      torque[i] += t;
      torque[j] += t;
    }
    const bool is_new = !list.touching[k];
    list.touching[k] = 1;
    counters.new_contacts += is_new;
    if (g.overlap > counters.max_overlap) {
      counters.max_overlap = g.overlap;
      counters.max_overlap_first = i;
      counters.max_overlap_second = j;
    }
    if constexpr (observe) sink->contact(i, j, r_ij, g, f, is_new);
  }
}

}  // namespace bagnold::dem
