// SPDX-License-Identifier: MIT
// Helpers that build particle sets and report contacts to a ChuteStatistics by hand, as the
// engine's force loop would.
#pragma once

#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/dem/state.hpp"

namespace bagnold::test {

// A state holding the given owned particles, flowing, at rest unless given velocities.
inline dem::State state_with(const std::vector<Vec3>& positions, double lx = 20.0, double lz = 10.0) {
  dem::State s;
  s.box.lx = lx;
  s.box.lz = lz;
  for (std::size_t k = 0; k < positions.size(); ++k) s.particles.add_owned(k, positions[k]);
  return s;
}

// Reports pair (i, j) with the normal force f_n (on i, along n = r_ij/|r_ij|) and tangential f_t.
inline void report(diagnostics::ChuteStatistics& stats, const dem::State& s, std::size_t i, std::size_t j,
                   double f_n, Vec3 f_t = {}, bool is_new = false, double v_n = 0.0,
                   std::array<double, 3> powers = {}) {
  const Vec3 r_ij = s.particles.position[i] - s.particles.position[j];
  contact::PairGeometry g;
  g.distance = norm(r_ij);
  g.n = (1.0 / g.distance) * r_ij;
  g.overlap = kDiameter - g.distance;
  g.v_n = v_n;
  contact::PairForce f;
  f.f_n = f_n;
  f.f_t = f_t;
  f.power_normal = powers[0];
  f.power_tangential = powers[1];
  f.power_slip = powers[2];
  stats.contact(i, j, r_ij, g, f, is_new);
}

}  // namespace bagnold::test
