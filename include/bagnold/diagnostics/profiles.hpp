// SPDX-License-Identifier: MIT
// Per-bin profiles derived from the bin sums of any set of samples (one block or all of them).
// Bins without flowing material hold NaN.
//
// Stress sign (derived from Eq. 1): with y up and g = (sin theta, -cos theta, 0), the balances
// d sigma_yx/dy = -rho g sin theta and d sigma_yy/dy = rho g cos theta of Eq. 1 hold for the
// Cauchy stress, tension positive: sigma_yy = -(weight above per area) < 0 and sigma_yx =
// +(downslope weight above per area) > 0. Its micro-mechanical form is
//   sigma_ab = -(1/V) [ sum_i m u'_a u'_b + sum_pairs r_ij,a F_ij,b ],
// r_ij = r_i - r_j, F_ij the contact force on i, u' the velocity about the local mean; row a is
// the plane normal (branch direction), column b the force direction, so the x-momentum balance
// across planes y = const reads sigma[y][x].
#pragma once

#include <array>
#include <vector>

#include "bagnold/diagnostics/bin_sums.hpp"
#include "bagnold/diagnostics/bins.hpp"

namespace bagnold::diagnostics {

using Tensor = std::array<double, 9>;  // row major, Cauchy sign (see above)

struct Profiles {
  std::vector<double> y;                     // bin centres [d above the base]
  std::vector<double> phi;                   // volume fraction (sphere-slab volumes)
  std::vector<std::array<double, 3>> velocity;  // mass-weighted mean; U = velocity[b][0]
  std::vector<double> gammadot;              // dU/dy, central differences
  std::vector<std::array<double, 3>> spin;   // mean angular velocity Omega
  // The spin balance: I n <u'_y omega'_a>, the spin the particles carry up across y = const per
  // area and time (fluctuations about the local mean flow, as T's), and the contacts' torque per
  // volume on them. Steady: d spin_flux/dy = torque.
  std::vector<std::array<double, 3>> spin_flux, torque;
  std::vector<double> temperature;           // T of Eq. 5 (translational + rotational)
  // T about each sample's own bin mean flow (its mean and the within-bin shear of that sample):
  // without the bin's motion as a whole from sample to sample, which T counts and which falls
  // with the box size (2000 against 8000 spheres: tests/regression/table2/finite_size).
  std::vector<double> temperature_own;
  std::vector<std::array<double, 6>> anisotropy;  // m<u'_a^2>/T, I<w'_a^2>/T, a = x,y,z (Fig. 15)
  std::vector<Tensor> sigma, sigma_kinetic, sigma_contact;
  std::vector<std::array<double, 4>> dissipation_parts;  // normal, tangential dashpot, slip, released
  std::vector<double> dissipation;           // D, energy per volume and time
  std::vector<double> gravity_power;         // rho g.u, the work of gravity per volume and time
  std::vector<double> coordination;          // contacts per particle (Sec. III.A)
  std::vector<std::array<double, 4>> z;      // Z_0, Z_1, Z_2, Z_>=3
  std::vector<double> force_ratio;           // <|F_2|/|F_1|>, particles with >= 2 contacts
  std::vector<double> force_cosine;          // <F_1.F_2/(|F_1||F_2|)>, same particles
  std::vector<double> q6;                    // Eq. 3 over the particles' mean bond harmonics
  std::vector<double> collision_frequency;   // nu: collisions per particle and time, each once
  std::vector<double> number;                // mean number of particles in the bin
};

Profiles compute_profiles(const BinSums& sums, const BinSpec& bins, double dt);

// f(w_n*) of Eq. 7 from the new contacts, w_n* = w_n / sqrt(T) with the local T of Eq. 5 (Sec. V):
// each collision weighted by 1/w_n* (collisions sample w_n* f), pooled over bins [first, last) and
// normalised to unit area on [0, kScaledMax).
inline constexpr std::size_t kScaledBins = 80;
inline constexpr double kScaledMax = 8.0;
std::vector<double> scaled_wn_density(const BinSums& sums, const Profiles& profiles,
                                      std::size_t first, std::size_t last);

}  // namespace bagnold::diagnostics
