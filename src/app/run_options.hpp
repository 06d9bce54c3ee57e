// SPDX-License-Identifier: MIT
// What a run is told besides its scene, for the chute and the shear box alike, and the command
// that continues it from its checkpoint.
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
  const io::CheckpointReader* restart_file = nullptr;  // it, opened and verified once
  std::vector<std::string> overrides;  // every --set of the run, a restart's stored ones included
  std::string scene_path;              // as given on the command line
  std::string launch;                  // "mpiexec -n 2", "srun -n 4", "" (launch.hpp)
  std::string binary = "bagnold";      // argv[0]
};

// The command that continues this run from OUT/checkpoint.h5, as the shell reads it back; the
// overrides travel in the checkpoint.
std::string continue_command(const config::Scene& scene, const RunOptions& options);

// The overrides one per line, as the checkpoint's attribute "overrides" holds them.
std::string overrides_text(const std::vector<std::string>& overrides);

}  // namespace bagnold::app
