// SPDX-License-Identifier: MIT
// Half Verlet list with a skin, and the contact history that must outlive it.
//
// Glossary
//   first    the particle of a pair with the lower global id; always owned, so each physical pair
//            is listed exactly once on the rank that owns its lower-id particle, and is always
//            evaluated with the same orientation (r_ij = r_first - r_second) whoever computes it.
//   second   owned or ghost. Forces on a ghost second are folded back to its owner afterwards.
//   image    an entry whose partner is a periodic image of an owned particle: second is that
//            particle itself, displaced by the entry's image shift, so that images need no ghost
//            slots (no copying before the forces, no folding back after).
//   u_t      tangential displacement of the pair since its contact began (A5), one per list entry.
//   touching the pair overlapped at the last force evaluation; a pair that overlaps now and did
//            not then is a new contact ("collision", Sec. V).
//   book     the same history keyed by (first's slot, second's global id): what survives a rebuild,
//            a migration or a restart.
//
// Rebuild: pack list -> book; reorder/migrate particles (book follows its owners); rebuild the
// list from cells; unpack book -> list.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "bagnold/core/particles.hpp"
#include "bagnold/neighbor/cell_grid.hpp"

namespace bagnold::neighbor {

// Entries [0, direct) pair a first with an owned particle or a ghost; entries [direct, pairs())
// are images (none unless the build was given image slots). Both parts are grouped by first, ascending.
struct VerletList {
  std::vector<std::uint32_t> offset;        // n_owned + 1; direct pairs of first i: [offset[i], offset[i+1])
  std::vector<std::uint32_t> image_offset;  // n_owned + 1; its images: [image_offset[i], image_offset[i+1])
  std::vector<std::uint32_t> first;         // owned index of the first, per pair (the force loop's)
  std::vector<std::uint32_t> second;        // local index of the partner
  std::vector<Vec3> image_shift;            // entry direct + m: r_second = position[second] + image_shift[m]
  std::vector<Vec3> u_t;                    // empty when the law keeps no tangential history
  std::vector<std::uint8_t> touching;
  std::vector<std::uint32_t> overlapping;  // the force loop's scratch, pairs() long: entries overlapping now
  std::size_t direct = 0;

  std::size_t pairs() const { return second.size(); }
};

// History of the touching pairs, grouped by first particle (owned index).
struct ContactBook {
  std::vector<std::uint32_t> offset;  // n_owned + 1
  std::vector<std::uint64_t> partner_id;
  std::vector<Vec3> u_t;

  std::size_t size() const { return partner_id.size(); }
  // Reorders to follow particles permuted so that new slot k holds old slot order[k].
  void permute(const std::vector<std::uint32_t>& order);
};

// Ghost slots [first, first + source.size()) that are periodic images: slot first + m images owned
// particle source[m], shifted by shift[m] (the halo plan's image part).
struct ImageSlots {
  std::uint32_t first = 0;
  std::span<const std::uint32_t> source;
  std::span<const Vec3> shift;
};

// All pairs (i owned, j) with id_i < id_j, |r_ij| < cutoff, not both frozen. A pair whose j is one
// of `images` becomes an image entry of j's particle, so the list never refers to those slots
// (parallel::drop_images removes them).
void build_verlet_list(const Particles& p, double cutoff, bool keep_tangential, CellGrid& grid,
                       VerletList& list, const ImageSlots& images = {});

// Into `book`, whose buffers are reused.
void pack_contacts(const Particles& p, const VerletList& list, ContactBook& book);
void unpack_contacts(const ContactBook& book, const Particles& p, VerletList& list);

// A permutation of the owned particles that sorts them by cell (better cache use in the force
// loop); ghosts are not touched.
std::vector<std::uint32_t> spatial_order(const Particles& p, double cell);
void permute_owned(Particles& p, const std::vector<std::uint32_t>& order);

}  // namespace bagnold::neighbor
