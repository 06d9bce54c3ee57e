// SPDX-License-Identifier: MIT
// Contact laws of Appendix A as small value types. A law is an elasticity (linear A4-A5, or Hertz
// A8-A9, which multiplies every term by delta^1/2) composed with a tangential part (none, spring,
// spring + Coulomb cap). Each exposes `evaluate(geometry, u_t, dt)` with no loops, MPI or
// allocation, and the capability flag `has_tangential`: a law without a tangential part keeps no
// history and applies no torque, and the force loop compiles that work away.
#pragma once

#include <algorithm>
#include <cmath>

#include "bagnold/contact/pair.hpp"

namespace bagnold::contact {

// Linear spring-dashpot: every term scaled by 1 (A4, A5).
struct Linear {
  static double scale(double /*overlap*/) { return 1.0; }
};

// Hertz: every term scaled by delta^1/2 (A8, A9).
struct Hertz {
  static double scale(double overlap) { return std::sqrt(overlap); }
};

struct NormalParams {
  double k_n = 0.0;
  double gamma_n = 0.0;
};

struct TangentialParams {
  double k_t = 0.0;
  double gamma_t = 0.0;
  double mu = 0.0;  // used only by a capped law
};

enum class Tangential { none, spring, coulomb };

template <class Elasticity, Tangential kTangential>
struct Law {
  static constexpr bool has_tangential = kTangential != Tangential::none;
  static constexpr bool has_coulomb = kTangential == Tangential::coulomb;

  NormalParams normal;
  TangentialParams tangential;

  // u_t is the tangential displacement since the contact began (A5); it is rotated into the
  // current contact plane, advanced by the slip of the last step and, under the Coulomb cap,
  // shortened so that |F_t| <= mu F_n. Returns the force on i.
  // Branch-free (selects, not ifs): the pair loop runs it over a chunk of contacts in SIMD lanes,
  // and whether a contact slides is a coin toss that a branch would mispredict.
  PairForce evaluate(const PairGeometry& g, Vec3& u_t, double dt) const {
    PairForce out;
    const double s = Elasticity::scale(g.overlap);
    const double damping_n = normal.gamma_n * kEffectiveMass;
    out.f_n = s * (normal.k_n * g.overlap - damping_n * g.v_n);  // A4 / A8
    out.power_normal = s * damping_n * g.v_n * g.v_n;
    if constexpr (has_tangential) {
      // Keep u_t in the contact plane at its length: the pair has rolled since the last step.
      const double u2 = norm2(u_t);
      u_t -= dot(u_t, g.n) * g.n;
      const double p2 = norm2(u_t);
      u_t *= p2 > 0.0 ? std::sqrt(u2 / p2) : 1.0;
      u_t += g.slip;
      const double damping_t = tangential.gamma_t * kEffectiveMass;
      const double k_t = s * tangential.k_t;
      out.f_t = -(k_t * u_t + (s * damping_t) * g.v_t);  // A5 / A9, restoring
      out.power_tangential = s * damping_t * norm2(g.v_t);
      if constexpr (has_coulomb) {
        const double cap = tangential.mu * std::max(out.f_n, 0.0);
        const double ft2 = norm2(out.f_t);
        const bool slides = ft2 > cap * cap;  // then ft2 > 0
        // Slip: rescale the force to the cap and the spring to match it (|F_t| = mu F_n).
        const double ft = std::sqrt(ft2);
        out.f_t *= slides ? cap / ft : 1.0;
        const double inv_k_t = k_t > 0.0 ? 1.0 / k_t : 0.0;
        const Vec3 u_slid = -inv_k_t * (out.f_t + (s * damping_t) * g.v_t);
        u_t = {slides ? u_slid.x : u_t.x, slides ? u_slid.y : u_t.y, slides ? u_slid.z : u_t.z};
        // Coulomb work: the cap times the distance slid, |u_trial - u_slid| = (|F_trial| - cap)/k_t
        // (both along F_trial). The drop in spring energy would add 1/2 k_t |slid|^2 per step.
        out.power_slip = slides ? cap * (ft - cap) * inv_k_t / dt : 0.0;
        out.sliding = slides;
      }
    }
    return out;
  }

  // The energy the tangential spring holds as the contact ends at zero overlap, lost with its
  // history: 1/2 k_t |u_t|^2 for the linear law; nothing for Hertz, whose k_t delta^1/2 vanishes.
  double released_energy(const Vec3& u_t) const {
    if constexpr (has_tangential) return 0.5 * Elasticity::scale(0.0) * tangential.k_t * norm2(u_t);
    return 0.0;
  }
};

}  // namespace bagnold::contact
