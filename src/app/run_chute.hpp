// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include "bagnold/config/scene.hpp"
namespace bagnold::app {

struct RunOptions {
  std::string out_dir;
  std::string restart;  // checkpoint to continue, "" = a new run
  int ranks = 1;
};

// Runs a chute scene into out_dir. Every input (scene, checkpoints) is checked before anything
// is written. Throws dem::NumericalFailure after writing what the run has so far.
void run_chute(const config::Scene& scene, const RunOptions& options);

}  // namespace bagnold::app
