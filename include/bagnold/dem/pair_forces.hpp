// SPDX-License-Identifier: MIT
// The pair loop: walks the Verlet list, builds each pair's geometry (A1, A2), lets the law
// evaluate it, and applies the force and torque. The law never sees the list.
//
// Flat passes over the list's pairs, not loops over each first particle's few partners:
// whether a list entry touches, how many partners a particle has and how many of them it
// touches are all close to coin tosses, and a branch on any of them is mispredicted about as
// often as not. The first pass only measures distances and collects the entries that overlap,
// without such a branch. The contacts are then taken a chunk at a time: gathered into
// structure-of-arrays form, evaluated in SIMD lanes (the geometry and the law have no branch),
// and their forces and history scattered back, in list order.
//
// Compiled only through src/dem/pair_loop.cpp, once for each instruction set the loop is
// dispatched on (pair_loop.hpp), into that set's namespace BAGNOLD_KERNEL_NS: copies of one
// template built for different sets must not share a symbol, which the linker would merge into
// one of them (AVX-512 code on a CPU without it).
#pragma once

#ifndef BAGNOLD_KERNEL_NS
#error "pair_forces.hpp is compiled through src/dem/pair_loop.cpp, which names the kernel's namespace"
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "bagnold/contact/laws.hpp"
#include "bagnold/core/particles.hpp"
#include "bagnold/dem/contact_chunk.hpp"
#include "bagnold/dem/contact_counters.hpp"
#include "bagnold/dem/contact_sink.hpp"
#include "bagnold/neighbor/verlet_list.hpp"

namespace bagnold::dem::BAGNOLD_KERNEL_NS {

// First pass: the entries [begin, end) that overlap now, ascending, into hit; returns how many.
// kImages: the part of the list past list.direct, whose seconds are displaced by their shifts.
// A pair that has parted forgets its history here (and tells the sink, on sampling steps, the
// spring energy lost with it); one that overlaps keeps its touching flag for the second pass to
// tell a new contact.
template <bool kHistory, bool kImages, class Law, class Sink>
std::size_t find_overlapping(const Law& law, const Particles& p, neighbor::VerletList& list, std::uint32_t begin,
                             std::uint32_t end, std::uint32_t* const hit, Sink sink) {
  constexpr bool observe = !std::is_same_v<Sink, std::nullptr_t>;
  constexpr double d2 = kDiameter * kDiameter;
  // Plain pointers, not the vectors: a store to the flags (bytes, which may alias anything) would
  // otherwise make every vector's data pointer be loaded again for the next entry.
  const Vec3* const position = p.position.data();
  const std::uint32_t* const first = list.first.data();
  const std::uint32_t* const second = list.second.data();
  const Vec3* const shift = list.image_shift.data();
  const std::size_t direct = list.direct;
  Vec3* const u_t = list.u_t.data();
  std::uint8_t* const touching = list.touching.data();
  std::size_t n_hit = 0;
  for (std::uint32_t k = begin; k < end; ++k) {
    Vec3 r_j = position[second[k]];
    if constexpr (kImages) r_j += shift[k - direct];
    const Vec3 r_ij = position[first[k]] - r_j;
    // !(>=): a NaN distance counts as a contact, as it always did, so the NaN reaches the forces.
    const std::uint8_t overlap = !(norm2(r_ij) >= d2);
    hit[n_hit] = k;
    n_hit += overlap;
    if constexpr (kHistory) {
      if (touching[k] > overlap) {  // rare: taken only as a contact ends
        if constexpr (observe) sink->contact_ended(first[k], second[k], r_ij, law.released_energy(u_t[k]));
        u_t[k] = {};
      }
    }
    touching[k] &= overlap;
  }
  return n_hit;
}

// Contacts hit[0, n) of the list into the chunk.
template <bool kHistory, bool kSpin, bool kImages>
void gather_contacts(const Particles& p, const neighbor::VerletList& list, const std::uint32_t* hit,
                     std::size_t n, ContactChunk& chunk) {
  for (std::size_t c = 0; c < n; ++c) {
    const std::uint32_t k = hit[c];
    const std::uint32_t i = list.first[k], j = list.second[k];
    Vec3 r_j = p.position[j];
    if constexpr (kImages) r_j += list.image_shift[k - list.direct];
    ContactChunk::store(chunk.r, c, p.position[i] - r_j);
    ContactChunk::store(chunk.v, c, p.velocity[i] - p.velocity[j]);
    if constexpr (kSpin) ContactChunk::store(chunk.w, c, p.spin[i] + p.spin[j]);
    if constexpr (kHistory) {
      ContactChunk::store(chunk.kick, c, p.kick[i] - p.kick[j]);
      ContactChunk::store(chunk.spin_kick, c, p.spin_kick[i] + p.spin_kick[j]);
      ContactChunk::store(chunk.u, c, list.u_t[k]);
    }
  }
}

// The geometry (A1, A2) and the law for contacts [0, n) of the chunk, one per SIMD lane.
template <class Law, bool kObserve>
void evaluate_contacts(const Law& law, double dt, std::size_t n, ContactChunk& chunk) {
  constexpr bool spin = Law::has_tangential || kObserve;
  using C = ContactChunk;
  // No `omp simd` here: it turns the law's local structs into per-lane arrays, which GCC 12
  // then does not vectorise; the plain loop it does (-fopt-info-vec).
  for (std::size_t c = 0; c < n; ++c) {
    const Vec3 r_ij = C::load(chunk.r, c);
    contact::PairGeometry g;
    g.distance = std::sqrt(norm2(r_ij));
    g.n = (1.0 / g.distance) * r_ij;
    g.overlap = kDiameter - g.distance;
    const Vec3 v_rel = C::load(chunk.v, c);
    g.v_n = dot(v_rel, g.n);  // A1
    if constexpr (spin) {
      // A2, with the contact point at the middle of the branch. The paper prints
      // -1/2 r_ij x (w_i + w_j); the surface velocities of the two spheres give
      // +1/2 r_ij x (w_i + w_j) = -1/2 (w_i + w_j) x r_ij (as in Silbert et al. 2001).
      g.v_t = v_rel - g.v_n * g.n + (0.5 * g.distance) * cross(g.n, C::load(chunk.w, c));
    }
    Vec3 u_t;
    if constexpr (Law::has_tangential) {
      // The velocities above are predicted for t + dt; the contact points moved with these
      // less the half kicks (engine.hpp), and that displacement is what loads the spring.
      const Vec3 dk = C::load(chunk.kick, c);
      const Vec3 moved_t = g.v_t - (dk - dot(dk, g.n) * g.n) -
                           (0.5 * g.distance) * cross(g.n, C::load(chunk.spin_kick, c));
      g.slip = dt * moved_t;
      u_t = C::load(chunk.u, c);
    }
    const contact::PairForce f = law.evaluate(g, u_t, dt);
    C::store(chunk.force, c, f.f_n * g.n + f.f_t);  // A3
    chunk.overlap[c] = g.overlap;
    if constexpr (Law::has_tangential) {
      C::store(chunk.torque, c, (-0.5 * g.distance) * cross(g.n, f.f_t));
      C::store(chunk.u, c, u_t);
    }
    if constexpr (kObserve) {
      C::store(chunk.n, c, g.n);
      C::store(chunk.v_t, c, g.v_t);
      C::store(chunk.slip, c, g.slip);
      C::store(chunk.f_t, c, f.f_t);
      chunk.distance[c] = g.distance;
      chunk.v_n[c] = g.v_n;
      chunk.f_n[c] = f.f_n;
      chunk.power_normal[c] = f.power_normal;
      chunk.power_tangential[c] = f.power_tangential;
      chunk.power_slip[c] = f.power_slip;
      chunk.sliding[c] = f.sliding ? 1.0 : 0.0;
    }
  }
}

// The contacts hit[0, n_hit) a chunk at a time: gathered, evaluated, and their forces and
// history scattered back, in list order. kImages: they are entries past list.direct.
template <class Law, bool kImages, class Sink>
void chunked_contacts(const Law& law, Particles& p, neighbor::VerletList& list, double dt, const std::uint32_t* hit,
                      std::size_t n_hit, ContactCounters& counters, Sink sink) {
  constexpr bool observe = !std::is_same_v<Sink, std::nullptr_t>;
  // Plain pointers and local counters, as in find_overlapping: the flag stores alias anything.
  Vec3* const force = p.force.data();
  Vec3* const torque = p.torque.data();
  const std::uint32_t* const first = list.first.data();
  const std::uint32_t* const second = list.second.data();
  Vec3* const u_t = list.u_t.data();
  std::uint8_t* const touching = list.touching.data();
  std::uint64_t new_contacts = 0;
  double max_overlap = counters.max_overlap;
  std::size_t max_first = counters.max_overlap_first, max_second = counters.max_overlap_second;
  ContactChunk chunk;
  for (std::size_t begin = 0; begin < n_hit; begin += ContactChunk::kSize) {
    const std::uint32_t* const chunk_hit = hit + begin;
    const std::size_t n = std::min(ContactChunk::kSize, n_hit - begin);
    gather_contacts<Law::has_tangential, Law::has_tangential || observe, kImages>(p, list, chunk_hit, n, chunk);
    evaluate_contacts<Law, observe>(law, dt, n, chunk);
    for (std::size_t c = 0; c < n; ++c) {
      const std::uint32_t k = chunk_hit[c];
      const std::uint32_t i = first[k], j = second[k];
      const Vec3 f = ContactChunk::load(chunk.force, c);
      force[i] += f;
      force[j] -= f;
      if constexpr (Law::has_tangential) {
        const Vec3 t = ContactChunk::load(chunk.torque, c);
        torque[i] += t;
        torque[j] += t;
        u_t[k] = ContactChunk::load(chunk.u, c);
      }
      const bool is_new = !touching[k];
      touching[k] = 1;
      new_contacts += is_new;
      if (chunk.overlap[c] > max_overlap) {
        max_overlap = chunk.overlap[c];
        max_first = i;
        max_second = j;
      }
      if constexpr (observe)
        sink->contact(i, j, ContactChunk::load(chunk.r, c), chunk.geometry(c), chunk.pair_force(c), is_new);
    }
  }
  counters.new_contacts += new_contacts;
  counters.max_overlap = max_overlap;
  counters.max_overlap_first = max_first;
  counters.max_overlap_second = max_second;
}

// Sink is ContactSink* (sampling steps) or std::nullptr_t (every other step: no observer code).
// The direct entries first, then the images. list.overlapping holds list.pairs() entries.
template <class Law, class Sink>
void pair_forces(const Law& law, Particles& p, neighbor::VerletList& list, double dt,
                 ContactCounters& counters, Sink sink) {
  constexpr bool history = Law::has_tangential;
  const auto direct = static_cast<std::uint32_t>(list.direct), end = static_cast<std::uint32_t>(list.pairs());
  std::uint32_t* const hit = list.overlapping.data();
  const std::size_t n_direct = find_overlapping<history, false>(law, p, list, 0, direct, hit, sink);
  const std::size_t n_images = find_overlapping<history, true>(law, p, list, direct, end, hit + n_direct, sink);
  chunked_contacts<Law, false>(law, p, list, dt, hit, n_direct, counters, sink);
  chunked_contacts<Law, true>(law, p, list, dt, hit + n_direct, n_images, counters, sink);
}

}  // namespace bagnold::dem::BAGNOLD_KERNEL_NS
