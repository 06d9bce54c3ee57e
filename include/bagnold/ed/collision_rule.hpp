// SPDX-License-Identifier: MIT
// Pair physics of the event-driven engine, free of any bookkeeping: when two hard spheres in straight
// flight touch, and what the collision of Sec. II does to them.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/core/particles.hpp"
#include "bagnold/core/vec3.hpp"

namespace bagnold::ed {

// Time until |dr + dv τ| = σ + g τ (spheres of diameter σ growing at rate g; g = 0 except while
// packing), or +∞ if the pair does not meet. A pair already touching or overlapping (by round-off)
// that approaches meets now (τ = 0), unless its approach is itself round-off (below 1e-12 of the
// speeds involved): such a pair has just collided and must not collide again.
inline double time_to_contact(const Vec3& dr, const Vec3& dv, double sigma, double growth) {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double a = norm2(dv) - growth * growth;
  const double b = dot(dr, dv) - sigma * growth;
  const double c = norm2(dr) - sigma * sigma;
  if (c <= 0.0) {
    const double noise = 1e-12 * (std::sqrt(norm2(dr) * norm2(dv)) + sigma * growth);
    if (-b > noise) return 0.0;
    if (a >= 0.0) return never;
    return (-b - std::sqrt(std::max(b * b - a * c, 0.0))) / a;  // separating, until growth catches up
  }
  if (b >= 0.0 && a >= 0.0) return never;
  const double disc = b * b - a * c;
  if (disc < 0.0) return never;
  return c / (std::sqrt(disc) - b);  // the earlier root, in the form that does not cancel
}

// The same for spheres of fixed diameter, without a branch: the pair test is the engine's inner
// loop, its outcome is unpredictable, and it must vectorise. The touching case (c ≤ 0) is the one
// above with g = 0, its noise test squared: −b > 1e-12 |dr| |dv|.
inline double time_to_contact(const Vec3& dr, const Vec3& dv, double sigma) {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double a = norm2(dv);
  const double b = dot(dr, dv);
  const double r2 = norm2(dr);
  const double c = r2 - sigma * sigma;
  const double disc = b * b - a * c;
  const double tau = c / (std::sqrt(std::max(disc, 0.0)) - b);
  const double apart = ((b < 0.0) & (disc >= 0.0)) ? tau : never;
  const double touching = ((b < 0.0) & (b * b > 1e-24 * r2 * a)) ? 0.0 : never;
  return c > 0.0 ? apart : touching;
}

struct CollisionOutcome {
  Vec3 impulse;       // J, on particle i; particle j receives −J
  Vec3 spin_change;   // Δω, the same for both particles
  double normal_speed = 0.0;  // w_n = −(v_i − v_j)·n̂ before the collision, > 0 when approaching
  double dissipated = 0.0;    // kinetic energy lost (translational + rotational)
};

// Rough inelastic spheres (Sec. II): at contact the relative velocity of the two contact points,
// g = v_i − v_j − (σ/2)(ω_i + ω_j) × n̂ with n̂ the unit vector from j to i, has its normal part
// turned into −e_n times itself and its tangential part into −e_t times itself (e_t = 1 perfectly
// rough, e_t = −1 smooth). Mass m = 1 and I = m d²/10 (particles.hpp). With growth rate g > 0
// (packing) the normal rule holds in the frame of the growing surfaces: g_n − g → −e_n (g_n − g).
inline CollisionOutcome collide_rough_spheres(const Vec3& n, const Vec3& dv, const Vec3& spin_sum,
                                              double sigma, double e_n, double e_t, double growth = 0.0) {
  const double radius = 0.5 * sigma;
  const Vec3 g = dv - radius * cross(spin_sum, n);
  const double g_n = dot(g, n);
  const Vec3 g_t = g - g_n * n;
  const double m_eff = 0.5 * kMass;                          // m_i m_j / (m_i + m_j)
  const double q = kInertia / (kMass * radius * radius);     // 4I/(m σ²) = 2/5
  const double m_t = m_eff * q / (1.0 + q);                  // tangential effective mass, m/7
  CollisionOutcome out;
  out.impulse = (-m_eff * (1.0 + e_n) * (g_n - growth)) * n - (m_t * (1.0 + e_t)) * g_t;
  out.spin_change = (-radius / kInertia) * cross(n, out.impulse);
  out.normal_speed = -dot(dv, n);
  out.dissipated = 0.5 * m_eff * (1.0 - e_n * e_n) * g_n * g_n + 0.5 * m_t * (1.0 - e_t * e_t) * norm2(g_t);
  return out;
}

}  // namespace bagnold::ed
