// SPDX-License-Identifier: MIT
// Progress lines while a DEM run goes: step, time, kinetic energy per particle, mean flow
// velocity, largest overlap, particle-steps/s and ETA.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "bagnold/core/particles.hpp"

namespace bagnold::app {

class Thermo {
 public:
  // first_step: the step the run starts from (a restart's), so that rates and ETA count this
  // run's steps only.
  Thermo(std::int64_t total_steps, std::size_t particles, std::int64_t first_step);
  static std::string header();
  // Line for the state after `step`, from values over all ranks: kinetic energy per flowing
  // particle, their mean x velocity, and the largest overlap since the last line.
  std::string line(std::int64_t step, double time, double kinetic_energy, double flow_velocity, double max_overlap);

 private:
  using Clock = std::chrono::steady_clock;
  std::int64_t total_;
  std::size_t particles_;
  Clock::time_point start_, last_;
  std::int64_t first_step_, last_step_;
};

// Mean x velocity of the flowing particles (the flow velocity down the slope).
double mean_flow_velocity(const Particles& p);

}  // namespace bagnold::app
