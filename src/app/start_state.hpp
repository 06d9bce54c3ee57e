// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>
#include "bagnold/config/scene.hpp"
#include "bagnold/dem/state.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "state_checkpoint.hpp"
namespace bagnold::app {

struct StartState {
  dem::State state;
  std::vector<double> statistics;  // running sums to continue (restart only)
  std::string origin;              // "pour", "initial <path>", "restart <path>"
  StoredLayout layout;             // how a restart's particles were shared among ranks
};

// The state a run begins from: --restart (the same run, continued; its scene must match),
// run.initial (a new run from a saved state, such as a shipped steady flow), or a pour.
// Every rank makes the same one (the pour is deterministic; each rank reads the checkpoint).
// Throws io::BadCheckpoint or config::InputError (both exit 2) for a checkpoint that cannot be used.
StartState start_state(const config::Scene& scene, const std::string& restart);

// Keeps this rank's share of the particles: on as many ranks as wrote a restart, each rank's own
// (so the run continues bit for bit; the layout keeps its ownership map), otherwise an equal
// block of the particles for the engine's first list build to distribute (the layout then has
// no map, and the run continues to round-off: the forces are kept, the list is rebuilt).
void keep_rank_share(StartState& start, const parallel::Communicator& comm);

}  // namespace bagnold::app
