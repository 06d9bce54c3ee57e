// SPDX-License-Identifier: MIT
// The chute's starting state (Appendix A): particles poured onto a flat floor and settled under
// vertical gravity, the lowest of them frozen as the rough base, then gravity tilted to theta.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "bagnold/config/scene.hpp"
#include "bagnold/dem/state.hpp"

namespace bagnold::setup {

using Log = std::function<void(const std::string&)>;
// Asked now and then during the pour whether to give it up (a signal); the same answer on every
// rank that pours, at the same step (the callers agree through a collective).
using ShouldStop = std::function<bool()>;

// Thrown by pour_chute when should_stop() said yes: there is no state of the run yet.
class PourStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Base particles per frozen layer and unit base area [1/d^2]: a random close-packed layer
// (number density 1.22/d^3, layer spacing ~0.82 d).
inline constexpr double kBaseLayerDensity = 1.0;

// The frozen base particles a pour makes for this scene (a double: absurd sizes must not wrap).
inline double base_particles(const config::Scene& scene) {
  return scene.chute.base_layers * scene.box.base_x * scene.box.base_z * kBaseLayerDensity;
}

// Random non-overlapping insertion of `n` spheres in [0, lx) x [0.5, ...) x [0, lz) at volume
// fraction `phi`, deterministic for a seed.
void insert_random(dem::State& state, std::size_t n, double phi, std::uint64_t seed);

// Maxwellian velocities of `temperature` [g d] for the particles not frozen, with no net momentum
// and exactly that temperature, (1/3N) sum |v|^2 = T; deterministic for a seed. Spins are kept.
void give_random_velocities(Particles& p, double temperature, std::uint64_t seed);

// Inserts particles.count + base particles, settles them on a floor, freezes the base, gives the
// flowing particles chute.initial_temperature (Sec. II: "random initial velocities") and tilts
// gravity. The returned state is at step 0 with forces to be evaluated. Throws PourStopped when
// should_stop (if given) says so.
dem::State pour_chute(const config::Scene& scene, const Log& log, const ShouldStop& should_stop = {});

// Kinetic energy (translational + rotational) per flowing particle.
double kinetic_energy_per_particle(const Particles& p);

}  // namespace bagnold::setup
