// SPDX-License-Identifier: MIT
// The halo plan: which ghosts a rank holds and where each comes from. It holds indices and
// periodic shifts only, never particle data; the verbs of communicator.hpp move data along it.
//
// Glossary
//   image  a ghost of one of this rank's own particles shifted by a periodic length
//          (ghost_source = the particle's index); on one rank the only kind of ghost.
//   copy   a ghost of another rank's particle (ghost_source = -1), possibly shifted too.
//
// Ghost slots, the same for the same owned particles, ownership map and width: copies by sending
// rank, each in its sender's order, then images (by owned index, then shift: z, x, x and z). Once
// the Verlet list has taken the images in as shifts (neighbor::build_verlet_list), drop_images
// removes their slots, the last ones: the plan's image part is then empty and only copies remain.
#pragma once

#include <cstdint>
#include <vector>

#include "bagnold/core/box.hpp"
#include "bagnold/core/particles.hpp"

namespace bagnold::parallel {

struct Halo {
  // Owned particles `source` sent to `rank` (this rank itself for the images), each displaced by
  // its `shift` (a multiple of the periodic lengths).
  struct Send {
    int rank = 0;
    std::vector<std::uint32_t> source;
    std::vector<Vec3> shift;
  };
  // Ghost slots [first, first + count) hold the particles `rank` sends here.
  struct Receive {
    int rank = 0;
    std::uint32_t first = 0, count = 0;
  };
  std::vector<Send> sends;        // this rank first (images), then the others, ascending
  std::vector<Receive> receives;  // in the same order: images (the last slots), then copies by sender
};

enum class Wrap { yes, no };

// What the per-step verbs move, as the contact law needs it: a normal-only law reads a partner's
// position and velocity and returns a force (a partner's spin never changes then, so the copy
// made at the build stays right); a law with a tangential part also reads its spin and half
// kicks, and returns a torque.
enum class Fields { normal, tangential };

// One rank: wraps the particles into the box (unless told not to: resuming a stored state) and
// appends every periodic image that lies within `width` of the box faces in x and z. The same
// code as Communicator::build_ghosts on one rank.
// Removes the image slots, the last ghost slots, from the particles and from the plan.
void drop_images(Particles& p, Halo& halo);

void build_periodic_ghosts(Particles& p, const Box& box, double width, Halo& halo, Wrap wrap = Wrap::yes);

}  // namespace bagnold::parallel
