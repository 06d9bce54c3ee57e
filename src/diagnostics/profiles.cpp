// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/profiles.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "bagnold/core/particles.hpp"
#include "bagnold/diagnostics/q6.hpp"

namespace bagnold::diagnostics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSphereVolume = std::numbers::pi / 6.0 * kDiameter * kDiameter * kDiameter;

// Full 3x3 from the Sym order of bin_sums.hpp.
Tensor full(const std::array<double, 6>& s) {
  return {s[xx], s[xy], s[xz], s[xy], s[yy], s[yz], s[xz], s[yz], s[zz]};
}

double ratio(double num, double den) { return den > 0.0 ? num / den : kNaN; }

// T about each sample's own mean flow in bin b: the within-sample least-squares line through the
// velocities (and spins) against eta, pooled over the samples,
//   sum_s sum_i m (u - U_s - B (eta - eta_s))^2 = C - B^2 V,
// C = sum m u^2 - sum_s P_s^2/M_s, V = sum m eta^2 - sum_s Q_s^2/M_s, B = (sum m u eta - sum_s P_s Q_s/M_s)/V.
// Each sample's mean takes sum (w m)^2 / M of the bin's weight (for n equal particles, one of n):
// the expectation of C is m <u'^2> (M - sum_s S_s/M_s), so that, not M, divides it. Without it, T
// about the mean of a bin of 50 spheres reads 2 % low.
double own_temperature(const BinSums& sums, std::size_t b) {
  const double number = (sums.at(b, field::mass) - sums.at(b, field::own_mean + 19)) / kMass;
  const double v = sums.at(b, field::eta + 1) - sums.at(b, field::own_mean + 18);
  double six_t = 0.0;
  for (int k = 0; k < 3; ++k) {  // the diagonal: xx, yy, zz
    const double cu = sums.at(b, field::velocity2 + k) - sums.at(b, field::own_mean + k);
    const double cw = sums.at(b, field::spin2 + k) - sums.at(b, field::own_mean + 6 + k);
    const double xu = sums.at(b, field::momentum_eta + k) - sums.at(b, field::own_mean + 12 + k);
    const double xw = sums.at(b, field::spin_eta + k) - sums.at(b, field::own_mean + 15 + k);
    six_t += (v > 0.0 ? cu - xu * xu / v : cu) + (kInertia / kMass) * (v > 0.0 ? cw - xw * xw / v : cw);
  }
  return six_t / (6.0 * number);
}

}  // namespace

Profiles compute_profiles(const BinSums& sums, const BinSpec& bins, double dt) {
  const std::size_t n = bins.count;
  const double samples = sums.samples();
  const double volume = bins.volume() * samples;  // bin volume times samples
  Profiles p;
  p.y.resize(n);
  p.phi.resize(n);
  p.velocity.resize(n);
  p.gammadot.resize(n);
  p.spin.resize(n);
  p.spin_flux.resize(n);
  p.torque.resize(n);
  p.temperature.resize(n);
  p.temperature_own.resize(n);
  p.anisotropy.resize(n);
  p.sigma.resize(n);
  p.sigma_kinetic.resize(n);
  p.sigma_contact.resize(n);
  p.dissipation_parts.resize(n);
  p.dissipation.resize(n);
  p.gravity_power.resize(n);
  p.coordination.resize(n);
  p.z.resize(n);
  p.force_ratio.resize(n);
  p.force_cosine.resize(n);
  p.q6.resize(n);
  p.collision_frequency.resize(n);
  p.number.resize(n);

  for (std::size_t b = 0; b < n; ++b) {
    p.y[b] = bins.centre(b);
    const double mass = sums.at(b, field::mass);
    const double number = mass / kMass;  // particle-samples
    const bool filled = mass > 0.0 && samples > 0.0;
    p.number[b] = samples > 0.0 ? number / samples : kNaN;
    p.phi[b] = samples > 0.0 ? number * kSphereVolume / volume : kNaN;

    // Fluctuations about the mean flow at each particle's own height (Eq. 5): within the bin the
    // mean is the mass-weighted least-squares line A + B eta through the velocities, eta the
    // centre's height above the bin centre. Taken about the bin's mean instead, a shear rate
    // gammadot adds gammadot^2 Var(eta) (w^2/12 + d^2/20 for bins of width w) to <u'_x^2>.
    // sum m (u_a - A_a - B_a eta)(u_b - A_b - B_b eta) = C_ab - B_a B_b V, with C_ab the sums
    // about the bin means and V = sum m (eta - mean eta)^2.
    const double eta_var = filled ? sums.at(b, field::eta + 1) - sums.at(b, field::eta) * sums.at(b, field::eta) / mass : 0.0;
    std::array<double, 3> slope_u{}, slope_w{};  // B_a of the velocity and the spin
    for (int k = 0; k < 3; ++k) {
      p.velocity[b][k] = ratio(sums.at(b, field::momentum + k), mass);
      p.spin[b][k] = ratio(sums.at(b, field::spin + k), mass);
      if (eta_var > 0.0) {
        const double eta_mean = sums.at(b, field::eta) / mass;
        slope_u[k] = (sums.at(b, field::momentum_eta + k) - sums.at(b, field::momentum + k) * eta_mean) / eta_var;
        slope_w[k] = (sums.at(b, field::spin_eta + k) - sums.at(b, field::spin + k) * eta_mean) / eta_var;
      }
    }
    std::array<double, 6> kin_u{}, kin_w{};  // sum m v'_a v'_b about the local mean flow
    static constexpr int kA[6] = {0, 1, 2, 0, 0, 1}, kB[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      const double pu_a = sums.at(b, field::momentum + kA[k]), pu_b = sums.at(b, field::momentum + kB[k]);
      const double pw_a = sums.at(b, field::spin + kA[k]), pw_b = sums.at(b, field::spin + kB[k]);
      const double shear_u = slope_u[kA[k]] * slope_u[kB[k]] * eta_var;
      const double shear_w = slope_w[kA[k]] * slope_w[kB[k]] * eta_var;
      kin_u[k] = filled ? sums.at(b, field::velocity2 + k) - pu_a * pu_b / mass - shear_u : 0.0;
      kin_w[k] = filled ? (kInertia / kMass) * (sums.at(b, field::spin2 + k) - pw_a * pw_b / mass - shear_w) : 0.0;
    }
    for (int k = 0; k < 3; ++k) {  // sum m u'_y w'_a about the local means, as kin_w's
      const double carried = sums.at(b, field::spin_flux + k) - sums.at(b, field::momentum + 1) * sums.at(b, field::spin + k) / mass -
                             slope_u[1] * slope_w[k] * eta_var;
      p.spin_flux[b][k] = filled ? (kInertia / kMass) * carried / volume : kNaN;
      p.torque[b][k] = samples > 0.0 ? sums.at(b, field::torque + k) / volume : kNaN;
    }
    // Eq. 5: 6T = <m u'^2 + I w'^2> per particle.
    const double six_t = kin_u[xx] + kin_u[yy] + kin_u[zz] + kin_w[xx] + kin_w[yy] + kin_w[zz];
    p.temperature[b] = filled ? six_t / (6.0 * number) : kNaN;
    p.temperature_own[b] = filled ? own_temperature(sums, b) : kNaN;
    for (int k = 0; k < 3; ++k) {  // Fig. 15
      p.anisotropy[b][k] = filled ? kin_u[k] / (number * p.temperature[b]) : kNaN;
      p.anisotropy[b][3 + k] = filled ? kin_w[k] / (number * p.temperature[b]) : kNaN;
    }

    const Tensor kinetic = full(kin_u);
    for (int k = 0; k < 9; ++k) {
      p.sigma_kinetic[b][k] = samples > 0.0 ? -kinetic[k] / volume : kNaN;
      p.sigma_contact[b][k] = samples > 0.0 ? -sums.at(b, field::contact_stress + k) / volume : kNaN;
      p.sigma[b][k] = p.sigma_kinetic[b][k] + p.sigma_contact[b][k];
    }

    double dissipation = 0.0;
    for (std::size_t k = 0; k < kDissipationChannels; ++k) {
      p.dissipation_parts[b][k] = samples > 0.0 ? sums.at(b, field::dissipation + k) / volume : kNaN;
      dissipation += p.dissipation_parts[b][k];
    }
    p.dissipation[b] = dissipation;
    p.gravity_power[b] = samples > 0.0 ? sums.at(b, field::gravity) / volume : kNaN;

    const double particles = sums.at(b, field::particles);
    p.coordination[b] = ratio(sums.at(b, field::contacts), particles);
    for (int k = 0; k < 4; ++k) p.z[b][k] = ratio(sums.at(b, field::z + k), particles);
    const double multi = sums.at(b, field::multi);
    p.force_ratio[b] = ratio(sums.at(b, field::force_ratio), multi);
    p.force_cosine[b] = ratio(sums.at(b, field::force_cosine), multi);
    const double q6_particles = sums.at(b, field::q6_particles);
    Harmonics6 mean{};
    for (std::size_t m = 0; m < mean.size(); ++m) mean[m] = ratio(sums.at(b, field::q6 + m), q6_particles);
    p.q6[b] = q6_particles > 0.0 ? q6_from_mean(mean) : kNaN;
    // Sec. V: collisions / (particles x sampled time), each collision counted once.
    p.collision_frequency[b] = filled ? sums.at(b, field::collisions) / (number * dt) : kNaN;
  }

  for (std::size_t b = 0; b < n; ++b) {
    const bool lo = b > 0 && std::isfinite(p.velocity[b - 1][0]);
    const bool hi = b + 1 < n && std::isfinite(p.velocity[b + 1][0]);
    const double u = p.velocity[b][0];
    if (lo && hi)
      p.gammadot[b] = (p.velocity[b + 1][0] - p.velocity[b - 1][0]) / (2.0 * bins.width);
    else if (hi && std::isfinite(u))
      p.gammadot[b] = (p.velocity[b + 1][0] - u) / bins.width;
    else if (lo && std::isfinite(u))
      p.gammadot[b] = (u - p.velocity[b - 1][0]) / bins.width;
    else
      p.gammadot[b] = kNaN;
  }
  return p;
}

std::vector<double> scaled_wn_density(const BinSums& sums, const Profiles& profiles,
                                      std::size_t first, std::size_t last) {
  constexpr double width = kScaledMax / kScaledBins;
  std::vector<double> counts(kScaledBins, 0.0);
  double total = 0.0;
  for (std::size_t b = first; b < last && b < sums.bins(); ++b) {
    const double t = profiles.temperature[b];
    if (!(t > 0.0)) continue;
    const double scale = 1.0 / std::sqrt(t);
    // Each raw slot's count spread uniformly over its scaled interval, weighted by 1/w_n*: a pair
    // approaching at w_n collides within a step with a chance proportional to w_n, so counting
    // collisions samples w_n f(w_n); f itself is what Eq. 7 describes (and the shear box writes).
    for (std::size_t k = 0; k < kRawBins; ++k) {
      const double c = sums.at(b, field::wn + k) / ((k + 0.5) * kRawWidth * scale);
      if (c == 0.0) continue;
      const double lo = k * kRawWidth * scale, hi = (k + 1) * kRawWidth * scale;
      for (auto s = static_cast<std::size_t>(lo / width); s < kScaledBins && s * width < hi; ++s) {
        const double inside = std::min(hi, (s + 1) * width) - std::max(lo, s * width);
        if (inside <= 0.0) continue;
        counts[s] += c * inside / (hi - lo);
        total += c * inside / (hi - lo);
      }
    }
  }
  for (double& c : counts) c = total > 0.0 ? c / (total * width) : 0.0;
  return counts;
}

}  // namespace bagnold::diagnostics
