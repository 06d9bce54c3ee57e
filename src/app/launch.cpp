// SPDX-License-Identifier: MIT
#include "launch.hpp"

#include <algorithm>
#include <cstdlib>

namespace bagnold::app {

namespace {
bool has(const char* name) { return std::getenv(name) != nullptr; }

std::string key_of(const std::string& assignment) {
  std::string key = assignment.substr(0, assignment.find('='));
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  return key;
}
}  // namespace

std::string detect_launcher() {
  // Open MPI's mpiexec leaves its own URI in its ranks' environment (4.x: ORTE, 5.x: PRRTE).
  if (has("OMPI_MCA_orte_hnp_uri") || has("OMPI_MCA_orte_launch") || has("PRTE_LAUNCHED")) return "mpiexec";
  // srun's tasks carry their step (mpiexec started inside a job does not set SLURM_STEP_ID in
  // its ranks, and was caught above for Open MPI).
  if (has("SLURM_STEP_ID") && (has("SLURM_STEP_NUM_TASKS") || has("SLURM_NTASKS"))) {
    const char* mpi = std::getenv("SLURM_MPI_TYPE");
    const bool typed = mpi != nullptr && *mpi != '\0' && std::string(mpi) != "none";
    return typed ? std::string("srun --mpi=") + mpi : "srun";
  }
  if (has("OMPI_COMM_WORLD_SIZE") || has("PMI_SIZE") || has("PMIX_RANK") || has("MPI_LOCALNRANKS")) return "mpiexec";
  return "";
}

std::string launch_command(const std::string& launcher, int ranks) {
  if (launcher.empty() && ranks <= 1) return "";
  return (launcher.empty() ? "mpiexec" : launcher) + " -n " + std::to_string(ranks);
}

std::string shell_quote(const std::string& arg) {
  const bool plain = !arg.empty() && std::all_of(arg.begin(), arg.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string_view("_./=:,+-@%").find(c) != std::string_view::npos;
  });
  if (plain) return arg;
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::vector<std::string> merge_overrides(const std::vector<std::string>& first, const std::vector<std::string>& then) {
  std::vector<std::string> all = first;
  all.insert(all.end(), then.begin(), then.end());
  std::vector<std::string> merged;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::string key = key_of(all[k]);
    const bool later = std::any_of(all.begin() + static_cast<std::ptrdiff_t>(k) + 1, all.end(),
                                   [&](const std::string& a) { return key_of(a) == key; });
    if (!later) merged.push_back(all[k]);
  }
  return merged;
}

}  // namespace bagnold::app
