// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>
#include "bagnold/config/scene.hpp"
#include "bagnold/dem/state.hpp"
namespace bagnold::app {

struct StartState {
  dem::State state;
  std::vector<double> statistics;  // running sums to continue (restart only)
  std::string origin;              // "pour", "initial <path>", "restart <path>"
};

// The state a run begins from: --restart (the same run, continued; its scene must match),
// run.initial (a new run from a saved state, such as a shipped steady flow), or a pour.
// Throws config::InputError for a checkpoint that cannot be used.
StartState start_state(const config::Scene& scene, const std::string& restart);

}  // namespace bagnold::app
