// SPDX-License-Identifier: MIT
// The scene's warnings (config::scene_warnings), printed once the run's inputs are accepted: a
// refused run prints its one error line and nothing else. On stderr, so that `bagnold check`
// prints the resolved scene alone on stdout, for scripts to read.
#pragma once

#include <iostream>

#include "bagnold/config/load.hpp"

namespace bagnold::app {

inline void print_warnings(const config::Scene& scene, int rank) {
  if (rank != 0) return;
  for (const auto& warning : config::scene_warnings(scene)) std::cerr << "warning: " << warning << '\n';
}

}  // namespace bagnold::app
