// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include "bagnold/config/scene.hpp"
#include "run_options.hpp"
namespace bagnold::app {
// Runs an event-driven shear-box scene into out_dir: summary.json and profiles.h5 with the same
// names as a chute run, checkpoint.h5 every output.checkpoint_every collisions, at the end, and
// when told to stop (a signal, run.wall_limit: then no summary, and the command that continues is
// printed); options.restart continues one. Returns the exit code: 0, or 3 when the run detected an
// overlap or an inelastic collapse (the verdict is in summary.json). Throws config::InputError or
// io::BadCheckpoint (exit 2) for a checkpoint that cannot be continued, before writing anything.
int run_shear_box(const config::Scene& scene, const RunOptions& options);
}  // namespace bagnold::app
