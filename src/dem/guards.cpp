// SPDX-License-Identifier: MIT
#include "bagnold/dem/guards.hpp"

#include <cmath>
#include <spdlog/fmt/fmt.h>

namespace bagnold::dem {

void check_overlap(const config::Scene& scene, const State& s, const ContactCounters& c) {
  if (!(c.max_overlap > kOverlapLimit)) return;
  throw NumericalFailure(fmt::format(
      "step {}: particles {} and {} overlap by {:.3f} d (limit {:.2f} d): the time step is too "
      "large or the contact too soft for this flow; reduce run.dt_factor (now {}) or raise "
      "contact.k_n (now {:g})",
      s.step, s.particles.id[c.max_overlap_first], s.particles.id[c.max_overlap_second],
      c.max_overlap, kOverlapLimit, scene.run.dt_factor, scene.contact.k_n));
}

void check_finite(const config::Scene& scene, const State& s) {
  const Particles& p = s.particles;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double sum = p.position[i].x + p.position[i].y + p.position[i].z + p.velocity[i].x +
                       p.velocity[i].y + p.velocity[i].z + p.spin[i].x + p.spin[i].y + p.spin[i].z;
    if (std::isfinite(sum)) continue;
    throw NumericalFailure(fmt::format(
        "step {}: particle {} has a non-finite position or velocity: the integration blew up; "
        "reduce run.dt_factor (now {})",
        s.step, p.id[i], scene.run.dt_factor));
  }
}

}  // namespace bagnold::dem
