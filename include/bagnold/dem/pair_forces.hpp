// SPDX-License-Identifier: MIT
// The pair loop: walks the Verlet list, builds each pair's geometry (A1, A2), lets the law
// evaluate it, and applies the force and torque. The law never sees the list.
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

// Sink is ContactSink* (sampling steps) or std::nullptr_t (every other step: no observer code).
template <class Law, class Sink>
void pair_forces(const Law& law, Particles& p, neighbor::VerletList& list, double dt,
                 ContactCounters& counters, Sink sink) {
  constexpr bool observe = !std::is_same_v<Sink, std::nullptr_t>;
  constexpr double d2 = kDiameter * kDiameter;
  Vec3* const force = p.force.data();
  Vec3* const torque = p.torque.data();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Vec3 ri = p.position[i];
    const Vec3 vi = p.velocity[i];
    const Vec3 wi = p.spin[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const std::uint32_t j = list.second[k];
      const Vec3 r_ij = ri - p.position[j];
      const double dist2 = norm2(r_ij);
      if (dist2 >= d2) {
        if (list.touching[k]) {
          list.touching[k] = 0;
          if constexpr (Law::has_tangential) list.u_t[k] = {};
        }
        continue;
      }
      contact::PairGeometry g;
      g.distance = std::sqrt(dist2);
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
    torque[i] += ti;
  }
}

}  // namespace bagnold::dem
