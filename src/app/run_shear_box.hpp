// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include "bagnold/config/scene.hpp"
namespace bagnold::app {
// Runs an event-driven shear-box scene into out_dir: summary.json and profiles.h5 with the same
// names as a chute run. Returns the exit code: 0, or 3 when the run detected an overlap or an
// inelastic collapse (the verdict is in summary.json).
int run_shear_box(const config::Scene& scene, const std::string& out_dir, int ranks);
}  // namespace bagnold::app
