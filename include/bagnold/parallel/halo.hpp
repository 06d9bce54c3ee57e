// SPDX-License-Identifier: MIT
// The halo: which ghosts a rank holds and where each comes from. Communication is four verbs on
// it — build ghosts, update ghosts (every step), reverse-accumulate ghost forces, and migrate (at
// rebuilds) — and knows nothing of the physics. This file is the one-rank halo: ghosts are the
// periodic images in x and z of the rank's own particles.
#pragma once

#include <vector>

#include "bagnold/core/box.hpp"
#include "bagnold/core/particles.hpp"

namespace bagnold::parallel {

struct Halo {
  std::vector<Vec3> shift;  // ghost k = owned particle ghost_source[n_owned + k] + shift[k]
};

enum class Wrap { yes, no };

// Wraps owned particles into the box (unless told not to: resuming a stored state) and appends
// every periodic image that lies within `width` of the box faces in x and z.
void build_periodic_ghosts(Particles& p, const Box& box, double width, Halo& halo, Wrap wrap = Wrap::yes);

// Copies position (plus shift), velocity, spin and the half kicks from each ghost's source.
void update_ghosts(Particles& p, const Halo& halo);

// Adds the force and torque collected on each ghost to its source.
void reverse_accumulate(Particles& p);

}  // namespace bagnold::parallel
