// SPDX-License-Identifier: MIT
// The pair loop: walks the Verlet list, builds each pair's geometry (A1, A2), lets the law
// evaluate it, and applies the force and torque. The law never sees the list.
//
// Two passes. Most entries of a list with a skin are pairs that do not touch, and whether an
// entry touches is close to a coin toss, so a branch on it would be mispredicted about as often
// as not. The first pass only measures distances, without such a branch, and collects the
// entries that overlap; the second evaluates those contacts. Both go through the list in its
// order, so the forces are summed in the same order as by one pass, to the bit.
#pragma once

#include <cmath>
#include <cstdint>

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
  list.overlapping.resize(list.pairs());
  std::uint32_t* const hit = list.overlapping.data();
  std::uint8_t* const touching = list.touching.data();
  std::size_t n_hit = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Vec3 ri = p.position[i];
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      // !(>=): a NaN distance counts as a contact, as it always did, so the NaN reaches the forces.
      const std::uint8_t overlap = !(norm2(ri - p.position[list.second[k]]) >= d2);
      hit[n_hit] = k;
      n_hit += overlap;
      if constexpr (kHistory) {
        if (touching[k] > overlap) list.u_t[k] = {};  // rare: taken only as a contact ends
      }
      touching[k] &= overlap;
    }
  }
  return n_hit;
}

// Sink is ContactSink* (sampling steps) or std::nullptr_t (every other step: no observer code).
template <class Law, class Sink>
void pair_forces(const Law& law, Particles& p, neighbor::VerletList& list, double dt,
                 ContactCounters& counters, Sink sink) {
  constexpr bool observe = !std::is_same_v<Sink, std::nullptr_t>;
  const std::size_t n_hit = find_overlapping<Law::has_tangential>(p, list);
  const std::uint32_t* const hit = list.overlapping.data();
  Vec3* const force = p.force.data();
  Vec3* const torque = p.torque.data();
  for (std::size_t i = 0, c = 0; c < n_hit; ++i) {
    const std::uint32_t end = list.offset[i + 1];
    if (hit[c] >= end) continue;  // no contact of i as first
    const Vec3 ri = p.position[i];
    const Vec3 vi = p.velocity[i];
    const Vec3 wi = p.spin[i];
    Vec3 fi{}, ti{};
    for (; c < n_hit && hit[c] < end; ++c) {
      const std::uint32_t k = hit[c];
      const std::uint32_t j = list.second[k];
      const Vec3 r_ij = ri - p.position[j];
      contact::PairGeometry g;
      g.distance = std::sqrt(norm2(r_ij));
      g.n = (1.0 / g.distance) * r_ij;
      g.overlap = kDiameter - g.distance;
      const Vec3 v_rel = vi - p.velocity[j];
      g.v_n = dot(v_rel, g.n);  // A1
      Vec3 dummy_u;
      Vec3& u_t = Law::has_tangential ? list.u_t[k] : dummy_u;
      if constexpr (Law::has_tangential || observe) {
        // A2, with the contact point at the middle of the branch. The paper prints
        // -1/2 r_ij x (w_i + w_j); the surface velocities of the two spheres give
        // +1/2 r_ij x (w_i + w_j) = -1/2 (w_i + w_j) x r_ij (as in Silbert et al. 2001).
        g.v_t = v_rel - g.v_n * g.n + (0.5 * g.distance) * cross(g.n, wi + p.spin[j]);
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
      fi += f_total;
      force[j] -= f_total;
      if constexpr (Law::has_tangential) {
        const Vec3 t = (-0.5 * g.distance) * cross(g.n, f.f_t);
        ti += t;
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
    force[i] += fi;
    if constexpr (Law::has_tangential) torque[i] += ti;
  }
}

}  // namespace bagnold::dem
