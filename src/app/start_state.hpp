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
  bool whole = true;               // every rank holds every particle (a pour)
};

// The state a run begins from: --restart (the same run, continued; its scene must match),
// run.initial (a new run from a saved state, such as a shipped steady flow), or a pour.
// A restart reads this rank's share of the checkpoint (read_rank_share), run.initial an equal
// block of its particles; a pour gives every rank the same whole state (it is deterministic),
// which keep_rank_share cuts to the rank's share. Collective. Throws io::BadCheckpoint or
// config::InputError (both exit 2) for a checkpoint that cannot be used. `restart_file`, when
// given, is the checkpoint at `restart` already opened; `should_stop` is asked during a pour
// (setup::PourStopped).
StartState start_state(const config::Scene& scene, const std::string& restart, const io::CheckpointReader* restart_file,
                       const parallel::Communicator& comm, const setup::ShouldStop& should_stop = {});

// Keeps this rank's share of a whole start state: an equal block of the particles for the
// engine's first list build to distribute (without an ownership map; the list is rebuilt). A
// restart's state is its share already, and stays as it is: on as many ranks as wrote it, each
// rank's own slab and ownership map (bit for bit); otherwise the run continues to round-off.
void keep_rank_share(StartState& start, const parallel::Communicator& comm);

}  // namespace bagnold::app
