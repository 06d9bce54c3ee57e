// SPDX-License-Identifier: MIT
// Why a run should stop early: SIGTERM, SIGINT or SIGUSR1 (what SLURM sends before a job's limit)
// or run.wall_limit reached. Every rank must stop at the same step, so ranks agree through `any`.
// The handlers are installed first thing in main(), so that a signal at any moment (start-up,
// pour, step loop, writing) is only noted, and the run stops at its next check.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace bagnold::app {

// Installs the handlers (SA_RESTART: no system call fails half done); a second SIGINT ends the
// process at once, for a user who does not want to wait for the checkpoint.
void install_stop_signals();
// The signal received so far (0 = none), and its name.
int stop_signal();
std::string signal_name(int signal);

class StopRequest {
 public:
  // wall_limit "HH:MM:SS" ("" = none); the run stops a margin before it, to write its checkpoint.
  explicit StopRequest(const std::string& wall_limit);
  // The reason to stop now ("" = go on); `any` ORs a flag over all ranks.
  std::string poll(const std::function<bool(bool)>& any) const;

 private:
  std::chrono::steady_clock::time_point start_;
  double limit_s_ = 0.0;
};

// "HH:MM:SS" -> seconds; -1 when malformed.
double parse_wall_limit(const std::string& text);

}  // namespace bagnold::app
