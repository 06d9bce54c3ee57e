// SPDX-License-Identifier: MIT
// The shear-box run of the event-driven engine (Sec. II): N rough inelastic hard spheres at volume
// fraction φ in a cubic Lees–Edwards box under simple shear γ̇ (or at rest, γ̇ = 0, elastic only),
// started from a random packing or an fcc lattice (packing.hpp, shear_box.start), equilibrated, then
// averaged over 4 blocks of equal collision count. err is one standard deviation of the 4 block
// values (sample deviation, n − 1): the paper's bars have length two standard deviations (Sec. III),
// so its bar is mean ± err. The verdict and the drifts behind it come from 16 sub-blocks, 4 to a
// block, and a watch on the clock stops a collapsing run (box_state.hpp). The TC model (engine.hpp)
// is on when spec.tc_duration > 0.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bagnold/config/scene.hpp"
#include "bagnold/ed/box_state.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/shear_box_state.hpp"

namespace bagnold::ed {

struct MeanErr {
  double mean = 0, err = 0;
};

struct ShearBoxResult {
  // "steady", "drifting" or "unknown" (box_state.hpp), or the failures "overlap" and
  // "inelastic_collapse"
  std::string flow_state;
  std::string order;            // "random" or "ordered": ordered when Q6 > kOrderedQ6
  std::string failure_message;  // one line explaining a failure (empty if none)
  bool stopped = false;          // ShearBoxHooks::pause asked to stop: nothing below is filled in
  std::uint64_t collisions = 0;  // in the averaging stage
  double wall_s = 0;             // whole run, packing included
  double collisions_per_s = 0;   // equilibration + averaging collisions over their wall time
  double sim_time = 0;           // simulated duration of the averaging stage
  // With the TC model: the share of the averaging's collisions it made elastic (unknown after a
  // restart from a checkpoint that did not count them)
  std::optional<double> tc_elastic_fraction;
  // Names as DESIGN.md's summary.json bulk (measurements.hpp defines each), plus alpha, T_wn, C of
  // the f(w_n) fit (wn_distribution.hpp).
  std::vector<std::pair<std::string, MeanErr>> bulk;
  // temperature, pressure, collision_rate, time_per_collision (box_state.hpp); empty after a failure
  std::vector<std::pair<std::string, Drift>> drifts;
  std::vector<double> wn_edges, wn_histogram;  // f(w_n), w_n in units of √(T/m), T of Eq. 5
};

// Q6 over collision normals (bond_order.hpp): random states measured with this code give 0.017
// (sheared, φ = 0.5, N = 500), 0.045–0.05 (sheared, φ = 0.56–0.58) and 0.07 (elastic glass at rest,
// φ = 0.6); the paper's DE values are below 0.025. A crystal's bonds give 0.575 (fcc) and an ordered
// sheared state of sliding close-packed layers has the same in-plane bonds. Calibrated on an fcc
// crystal of this code (φ = 0.60, elastic, at rest: 0.53; test_shear_box.cpp), the threshold calls a
// state ordered once about 28% of its collisions are crystal-like.
inline constexpr double kOrderedQ6 = 0.15;

using Progress = std::function<void(const std::string& line)>;
// Makes the state to save (a copy of every array: call it only to save).
using StateMaker = std::function<ShearBoxState()>;

struct ShearBoxHooks {
  Progress progress;
  // Asked at the start of equilibration and at every pause of the engine after it, at most
  // kClockWindow collisions apart, with the collision count so far (equilibration included): true
  // stops the run there (ShearBoxResult::stopped); a run continued from that state ends as one that
  // never stopped.
  std::function<bool(std::uint64_t collisions, const StateMaker& state)> pause;
  // Once, when the averaging is over and found no overlap: the final state.
  std::function<void(const StateMaker& state)> finished;
};

// Mean and one standard deviation (n − 1) of block values.
MeanErr mean_err(const std::vector<double>& values);

inline constexpr const char* kErrorConvention =
    "err = one standard deviation of the block means (the paper's bar is mean ± err)";

// The engine that a state saved by this spec continues; throws std::invalid_argument naming what
// does not fit (the spec's particle count, the stage's blocks, the engine's arrays).
Engine continued_engine(const config::ShearBoxSpec& spec, const ShearBoxState& saved);

// Throws std::invalid_argument naming the shear_box key of a bad spec, or what does not fit in a
// saved state. `resume`: a state saved by this spec and seed to continue from (no packing then).
ShearBoxResult run_shear_box(const config::ShearBoxSpec& spec, std::uint64_t seed, const ShearBoxHooks& hooks,
                             const ShearBoxState* resume = nullptr);

}  // namespace bagnold::ed
