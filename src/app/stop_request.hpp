// SPDX-License-Identifier: MIT
// Why a run should stop early: SIGTERM or SIGUSR1 (what SLURM sends before a job's limit) or
// run.wall_limit reached. Every rank must stop at the same step, so ranks agree through `any`.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace bagnold::app {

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
