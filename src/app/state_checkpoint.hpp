// SPDX-License-Identifier: MIT
// A DEM run's complete state <-> the checkpoint file's arrays: particles (in their local order),
// forces of the current step, contact history, positions at the last list build, clock, gravity,
// box, the diagnostics' running sums and the resolved scene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bagnold/config/scene.hpp"
#include "bagnold/dem/state.hpp"
#include "bagnold/io/checkpoint_file.hpp"
#include "bagnold/parallel/communicator.hpp"
#include "bagnold/parallel/ownership.hpp"

namespace bagnold::app {

// Collective. This rank's part of the checkpoint file (io::write_checkpoint writes all ranks'
// parts into one file): its particles in their local order, with their contact history and
// positions at the last build, as slabs of the file's arrays (so that a restart on as many ranks
// continues bit for bit); its particle count; its own statistics sums, and on every rank the
// sums over ranks (statistics_block: the size of one block of sums,
// diagnostics::BinSums::values()); the ownership map, when there is one. No rank holds another's
// particles.
io::CheckpointData rank_checkpoint(const config::Scene& scene, const dem::State& state,
                                   const std::vector<double>& statistics, std::size_t statistics_block,
                                   const parallel::OwnershipMap* ownership, const parallel::Communicator& comm);

// What rank `rank` of `ranks` reads of a checkpoint to continue it: on as many ranks as wrote it,
// the slab it wrote (bit for bit); otherwise the particles [N rank / ranks, N (rank + 1) / ranks)
// of the file, for the engine's first list build to send to their owners (not bit for bit).
// With them their contact history, and the file's one-rank arrays (clock, statistics over
// ranks, counts, ownership map) whole. Throws io::BadCheckpoint when they do not fit together.
// equal_blocks: the equal block whatever the rank count (a new run from a saved state, which the
// engine distributes afresh).
struct RankShare {
  io::CheckpointData data;       // laid out as a whole checkpoint of these particles
  std::uint64_t particles = 0;  // in the whole file
  bool own = false;              // the slab this rank wrote
};
RankShare read_rank_share(const io::CheckpointReader& file, int rank, int ranks, bool equal_blocks = false);

// The state stored in a checkpoint (whole, or a rank's share); throws io::BadCheckpoint when arrays
// do not fit together or the checkpoint is not a chute's.
dem::State state_from_checkpoint(const io::CheckpointData& data, const std::string& path);

// How the checkpoint's particles were shared: particles per rank, in file order (one rank for a
// checkpoint without the record), and the ownership map if one was stored.
struct StoredLayout {
  std::vector<std::uint64_t> rank_counts;
  std::optional<parallel::OwnershipMap> ownership;
};
StoredLayout layout_from_checkpoint(const io::CheckpointData& data, std::size_t particles, const std::string& path);

// The share of ChuteStatistics::pack() sums that `rank` restores: all of them on rank 0, none
// elsewhere (the counts of samples and blocks and the sample times, the same on every rank, are
// kept everywhere), so that sums over ranks stay what they were.
std::vector<double> statistics_share(std::vector<double> packed, std::size_t statistics_block, int rank);

// What `rank` of `ranks` restores from its share of a checkpoint (read_rank_share): its own sums
// where the checkpoint was written on as many ranks (bit for bit: rank 0 must not get the sums
// over ranks there), else statistics_share of the sums over ranks.
std::vector<double> restored_statistics(const io::CheckpointData& data, std::size_t statistics_block, int rank,
                                        int ranks);

// The scene keys that decide the trajectory; a restart refuses a checkpoint whose differ.
std::string trajectory_fingerprint(const config::Scene& scene);

// "chute" or "shear_box": the engine a checkpoint's state is for (its attribute "kind"; a
// checkpoint without one is a chute's).
std::string checkpoint_kind(const io::CheckpointData& data);
std::string scene_kind_name(config::SceneKind kind);
// Throws config::InputError (exit 2, one line) when the checkpoint is for another kind of scene.
void refuse_other_kind(const config::Scene& scene, const io::CheckpointData& data, const std::string& path);

// Throws config::InputError (exit 2, one line naming the first key that differs) unless the
// checkpoint was written for this scene's trajectory, compared over the keys its kind reads (only
// run.steps, run.wall_limit, run.thermo_every and output.* may change).
void refuse_other_scene(const config::Scene& scene, const io::CheckpointData& data, const std::string& path);

}  // namespace bagnold::app
