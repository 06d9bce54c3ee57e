// SPDX-License-Identifier: MIT
// How this process was started, so that the command a run prints to continue it can be pasted as
// it is: the launcher and its rank count (from the environment the launcher leaves), the binary
// as it was called, and shell quoting for the arguments.
#pragma once

#include <string>
#include <vector>

namespace bagnold::app {

// "mpiexec" (Open MPI, MPICH), "srun [--mpi=TYPE]" (SLURM's srun), or "" for a process started
// without a launcher. Call it before MPI_Init: a singleton's MPI_Init sets launcher variables.
std::string detect_launcher();

// The launcher with its rank count ("mpiexec -n 2"); "" for one rank without a launcher.
std::string launch_command(const std::string& launcher, int ranks);

// The argument as a POSIX shell reads it back: unchanged when plain, in single quotes otherwise.
std::string shell_quote(const std::string& arg);

// Overrides with each key once, at the place of its last setting ("key=value" strings; the last
// of a key wins, as in config::load_scene).
std::vector<std::string> merge_overrides(const std::vector<std::string>& first, const std::vector<std::string>& then);

}  // namespace bagnold::app
