// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>
#include "bagnold/config/scene.hpp"
#include "bagnold/io/checkpoint_file.hpp"
namespace bagnold::app {

struct RunOptions {
  std::string out_dir;
  std::string restart;  // checkpoint to continue, "" = a new run
  int ranks = 1;
  const io::CheckpointData* restart_data = nullptr;  // its contents, read once
  std::vector<std::string> overrides;  // every --set of the run, a restart's stored ones included
  std::string scene_path;              // as given on the command line
  std::string launch;                  // "mpiexec -n 2", "srun -n 4", "" (launch.hpp)
  std::string binary = "bagnold";      // argv[0]
};

// Runs a chute scene into out_dir. Every input (scene, checkpoints) is checked before anything
// is written. Throws dem::NumericalFailure after writing what the run has so far.
void run_chute(const config::Scene& scene, const RunOptions& options);

}  // namespace bagnold::app
