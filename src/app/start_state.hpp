// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>
#include "bagnold/config/scene.hpp"
#include "bagnold/dem/state.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "bagnold/setup/chute.hpp"
#include "state_checkpoint.hpp"
namespace bagnold::app {

struct StartState {
  dem::State state;
  // A restart's record of the run so far: the attributes, the statistics (summed, and by rank),
  // and the counters kept across restarts (block_steps, rebuilds); empty otherwise.
  io::CheckpointData record;
  std::string origin;              // "pour", "initial <path>", "restart <path>"
  std::string run_origin;          // how the run began: origin, or what a restart's checkpoint says
  StoredLayout layout;             // how a restart's particles were shared among ranks
};

// The state a run begins from: --restart (the same run, continued; its scene must match),
// run.initial (a new run from a saved state, such as a shipped steady flow), or a pour.
// Every rank makes the same one (the pour is deterministic; each rank reads the checkpoint).
// Throws io::BadCheckpoint or config::InputError (both exit 2) for a checkpoint that cannot be used.
// `restart_data`, when given, is the checkpoint at `restart` already read; `should_stop` is asked
// during a pour (setup::PourStopped).
StartState start_state(const config::Scene& scene, const std::string& restart,
                       const io::CheckpointData* restart_data = nullptr, const setup::ShouldStop& should_stop = {});

// Keeps this rank's share of the particles: on as many ranks as wrote a restart, each rank's own
// (so the run continues bit for bit; the layout keeps its ownership map), otherwise an equal
// block of the particles for the engine's first list build to distribute (the layout then has
// no map, and the run continues to round-off: the forces are kept, the list is rebuilt).
void keep_rank_share(StartState& start, const parallel::Communicator& comm);

}  // namespace bagnold::app
