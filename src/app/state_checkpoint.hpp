// SPDX-License-Identifier: MIT
// A DEM run's complete state <-> the checkpoint file's arrays: particles (in their local order),
// forces of the current step, contact history, positions at the last list build, clock, gravity,
// box, the diagnostics' running sums and the resolved scene.
#pragma once

#include <string>
#include <vector>

#include "bagnold/config/scene.hpp"
#include "bagnold/dem/state.hpp"
#include "bagnold/io/checkpoint_file.hpp"

namespace bagnold::app {

io::CheckpointData to_checkpoint(const config::Scene& scene, const dem::State& state,
                                 const std::vector<double>& statistics);

// The state stored in a checkpoint; throws io::BadCheckpoint when arrays do not fit together.
dem::State state_from_checkpoint(const io::CheckpointData& data, const std::string& path);

// The scene keys that decide the trajectory; a restart refuses a checkpoint whose differ.
std::string trajectory_fingerprint(const config::Scene& scene);

}  // namespace bagnold::app
