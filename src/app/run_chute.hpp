// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include "bagnold/config/scene.hpp"
namespace bagnold::app {
// Runs a chute scene into out_dir (created here). Throws NumericalFailure after writing what the
// run has so far.
void run_chute(const config::Scene& scene, const std::string& out_dir, int ranks);
}  // namespace bagnold::app
