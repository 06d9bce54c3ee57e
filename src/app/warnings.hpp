// SPDX-License-Identifier: MIT
// The scene's warnings (config::scene_warnings), printed once the run's inputs are accepted: a
// refused run prints its one error line and nothing else. On stderr, so that `bagnold check`
// prints the resolved scene alone on stdout, for scripts to read.
#pragma once

#include <cmath>
#include <iostream>
#include <spdlog/fmt/fmt.h>

#include "bagnold/config/load.hpp"
#include "bagnold/dem/binary_collision.hpp"

namespace bagnold::app {

inline void print_warnings(const config::Scene& scene, int rank) {
  if (rank != 0) return;
  for (const auto& warning : config::scene_warnings(scene)) std::cerr << "warning: " << warning << '\n';
}

// What the time step does to one binary collision (dem::integration_check): more than 1 % off in
// e_n biases every collision-dominated observable by about as much.
inline void print_integration_warning(const dem::IntegrationCheck& check, int rank) {
  if (rank != 0 || std::abs(check.restitution_error()) <= 0.01) return;
  std::cerr << fmt::format(
      "warning: run.dt_factor = {}: an isolated collision integrated at this step ends with e_n = {:.3f} instead "
      "of {:.3f} ({:+.1f} %, contact time {:+.1f} %): the step {} energy at every collision; reduce run.dt_factor\n",
      check.dt_factor, check.restitution, check.restitution_reference, 100 * check.restitution_error(),
      100 * check.contact_time_error(), check.restitution_error() > 0 ? "adds" : "removes");
}

}  // namespace bagnold::app
