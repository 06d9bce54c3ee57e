// SPDX-License-Identifier: MIT
// The output folder of a run, claimed before any work: checked (a folder or creatable, writable,
// not a file), locked for as long as the run lives (DIR/.lock: an flock on an open descriptor,
// holding "pid host"; the kernel drops it when the process ends, so the lock of a dead run is
// stale and taken over), and kept from being overwritten: a new run into a folder that holds
// another run's checkpoint or summary is refused unless told --restart or --overwrite.
#pragma once

#include <string>
#include <vector>

#include "bagnold/parallel/communicator.hpp"

namespace bagnold::app {

struct ClaimOptions {
  bool restart = false;    // the run continues a checkpoint (into this folder or from another)
  bool overwrite = false;  // a new run may replace what the folder holds
};

class OutputClaim {
 public:
  // Collective: rank 0 checks, creates and locks; every rank throws the same config::InputError
  // (exit 2, one line) when the folder cannot be used.
  OutputClaim(const std::string& dir, const ClaimOptions& options, const parallel::Communicator& comm);
  OutputClaim(const OutputClaim&) = delete;
  OutputClaim& operator=(const OutputClaim&) = delete;
  // Drops the lock, and the folders the claim made if the run left them empty.
  ~OutputClaim();

 private:
  void release();

  std::string dir_;
  int fd_ = -1;                       // the locked DIR/.lock (rank 0)
  std::vector<std::string> created_;  // folders made by the claim, innermost last
};

// The files of a run in its folder, which --overwrite removes before a new run starts.
const std::vector<std::string>& run_files();

}  // namespace bagnold::app
