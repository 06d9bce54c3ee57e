// SPDX-License-Identifier: MIT
// A particle that has left the bed: far above any free surface the scene can have, or faster than
// any flow of it can make a particle. Such a particle is a blow-up (or a damaged start state) that
// the overlap and finiteness guards miss, and left alone it makes every step rebuild the lists
// over a cell grid as tall as its height. Both bounds follow from the scene:
//   H      = N / (A n_loose), the height of the flowing particles at the pour's loose packing
//            (phi = 0.35; every bed of the scene is denser, so lower);
//   height > base top + 2 H + 10 d  (more than H + 10 d above the highest free surface);
//   speed  > 10 sqrt(2 g H) + g t   (ten times the free-fall speed from the top of that column,
//            plus what free fall adds over the time t the run has simulated: an accelerating
//            flow stays below it).
// Above the height bound, a particle within 5 rms of the mean velocity of the flow is carried by it:
// the flow has accelerated and dilated (e_n = 0.9 without friction, Sec. II), which is reported as
// such; one faster than that, or any particle beyond the speed bound, is a blow-up.
#pragma once

#include "bagnold/config/scene.hpp"
#include "bagnold/dem/state.hpp"

namespace bagnold::app {

struct EscapeBounds {
  double loose_height = 0.0;  // H [d]
  double y_max = 0.0;         // highest centre allowed [d]
  double free_fall = 0.0;     // sqrt(2 g H) [sqrt(g d)]
};

EscapeBounds escape_bounds(const config::Scene& scene, double base_top);

// Throws dem::NumericalFailure naming the particle, the step and the key to change, for the
// first owned flowing particle beyond a bound. `start` marks the state a run starts from (a
// checkpoint), whose escapees no step of this run has made.
void check_escape(const config::Scene& scene, const dem::State& state, const EscapeBounds& bounds, bool start);

}  // namespace bagnold::app
