// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>
#include "bagnold/config/scene.hpp"
#include "run_options.hpp"
namespace bagnold::app {

// Runs a chute scene into out_dir. Every input (scene, checkpoints) is checked before anything
// is written. Throws dem::NumericalFailure after writing what the run has so far.
void run_chute(const config::Scene& scene, const RunOptions& options);

}  // namespace bagnold::app
