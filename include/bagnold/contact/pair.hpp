// SPDX-License-Identifier: MIT
// What a contact law sees of one pair (i, j) and what it returns. Convention of Appendix A:
// r_ij = r_i - r_j, n = r_ij/|r_ij|, overlap delta = d - |r_ij| (> 0 in contact); forces act on i,
// the opposite on j.
#pragma once

#include "bagnold/core/vec3.hpp"

namespace bagnold::contact {

struct PairGeometry {
  Vec3 n;           // unit normal, from j to i
  double distance;  // |r_ij|
  double overlap;   // delta = d - |r_ij|
  double v_n;       // (v_i - v_j) . n                                       (A1)
  Vec3 v_t;         // tangential relative velocity of the contact point    (A2)
  Vec3 slip;        // tangential displacement of the contact points over the last step
};

struct PairForce {
  double f_n = 0.0;  // normal force on i along n (positive = repulsive)
  Vec3 f_t;          // tangential force on i
  // Power dissipated by this contact (for the diagnostics): normal and tangential dashpots, and
  // the Coulomb work per unit time while the cap makes it slide (mu F_n x distance slid / dt).
  double power_normal = 0.0;
  double power_tangential = 0.0;
  double power_slip = 0.0;
  bool sliding = false;
};

// Monodisperse spheres of unit mass: m_eff = m_i m_j / (m_i + m_j) = 1/2.
inline constexpr double kEffectiveMass = 0.5;

}  // namespace bagnold::contact
