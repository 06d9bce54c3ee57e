// SPDX-License-Identifier: MIT
#include "thermo.hpp"

#include <spdlog/fmt/fmt.h>

namespace bagnold::app {

Thermo::Thermo(std::int64_t total_steps, std::size_t particles, std::int64_t first_step)
    : total_(total_steps), particles_(particles), start_(Clock::now()), last_(start_), first_step_(first_step),
      last_step_(first_step) {}

std::string Thermo::header() {
  return fmt::format("{:>10} {:>10} {:>12} {:>10} {:>10} {:>12} {:>9}", "step", "time", "KE/particle",
                     "U_mean", "overlap", "p-steps/s", "ETA");
}

std::string Thermo::line(std::int64_t step, double time, double kinetic_energy, double flow_velocity,
                         double max_overlap) {
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - last_).count();
  const double rate = dt > 0 ? (step - last_step_) * static_cast<double>(particles_) / dt : 0.0;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = step > first_step_ ? elapsed * static_cast<double>(total_ - step) / static_cast<double>(step - first_step_) : 0.0;
  last_ = now;
  last_step_ = step;
  return fmt::format("{:>10} {:>10.3f} {:>12.5e} {:>10.4f} {:>10.2e} {:>12.3e} {:>8.0f}s", step, time,
                     kinetic_energy, flow_velocity, max_overlap, rate, eta);
}

double mean_flow_velocity(const Particles& p) {
  double u = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.frozen[i]) continue;
    u += p.velocity[i].x;
    ++n;
  }
  return n ? u / n : 0.0;
}

}  // namespace bagnold::app
