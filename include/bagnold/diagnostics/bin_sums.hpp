// SPDX-License-Identifier: MIT
// The sums one rank accumulates per height bin over the samples of one block, in one flat array
// of doubles (so a reduction across ranks is one element-wise sum). Layout: bin b, field f at
// values[b * kFields + f]; then the whole bed's sums (bed::, every flowing particle and every
// contact, binned or not: the energy balance); the sample count is the last element.
//
// Particle sums carry the sphere-slab weight w (bins.hpp); contact statistics of a particle go
// to the bin of its centre; contact sums (stress, dissipation, collisions) are pair sums.
#pragma once

#include <cstddef>
#include <vector>

namespace bagnold::diagnostics {

// Raw histogram of the precollisional normal approach speed w_n = -v_n [sqrt(g d)] of new
// contacts (Sec. V): kRawBins bins of kRawWidth from 0, then one overflow bin.
inline constexpr std::size_t kRawBins = 800;
inline constexpr double kRawWidth = 0.005;

// What counts as a contact force in the force-ratio variants: the total contact force of every
// contact (what bulk.force_ratio reports), its normal part alone, the total force of contacts
// between flowing particles only (base contacts out), and of compressive contacts only (F_n > 0:
// the tensile end of a damped contact out).
enum ForceVariant : std::size_t { total_force, normal_force, flowing_contacts, compressive_contacts };
inline constexpr std::size_t kForceVariants = 4, kForceVariantFields = 5;

// The channels of the dissipation: normal dashpot, tangential dashpot, Coulomb slip, and the
// tangential spring's energy released when a contact ends (its history is dropped).
inline constexpr std::size_t kDissipationChannels = 4;

// Symmetric 3x3 components in this order.
enum Sym : std::size_t { xx, yy, zz, xy, xz, yz };

namespace field {
// eta = y - y_c is a particle centre's height above its bin's centre: the eta moments let the
// profiles subtract the mean flow at each particle's own height (a linear fit within the bin),
// not the bin's mean, from the fluctuations (Eq. 5).
inline constexpr std::size_t mass = 0;      // sum w m
inline constexpr std::size_t momentum = 1;  // sum w m u (3)
inline constexpr std::size_t velocity2 = 4; // sum w m u_a u_b (6, Sym order)
inline constexpr std::size_t spin = 10;     // sum w m omega (3)
inline constexpr std::size_t spin2 = 13;    // sum w m omega_a omega_b (6)
inline constexpr std::size_t eta = 19;      // sum w m eta, sum w m eta^2 (2)
inline constexpr std::size_t momentum_eta = 21;// sum w m u eta (3)
inline constexpr std::size_t spin_eta = 24; // sum w m omega eta (3)
inline constexpr std::size_t gravity = 27;  // sum w m g.u: the power of gravity
inline constexpr std::size_t particles = 28;// particles with their centre in the bin
inline constexpr std::size_t contacts = 29; // their contacts
inline constexpr std::size_t z = 30;        // of them with 0, 1, 2, >= 3 contacts (4)
inline constexpr std::size_t multi = 34;    // of them with >= 2 contacts
inline constexpr std::size_t force_ratio = 35;// sum |F_2| / |F_1| over those
inline constexpr std::size_t force_cosine = 36;// sum F_1.F_2 / (|F_1| |F_2|) over those
inline constexpr std::size_t q6_particles = 37;// of them with >= 1 contact
inline constexpr std::size_t q6 = 38;       // sum of their mean Y_6m, m = 0..6, (re, im) (14)
// The force ratio and cosine as a reader of Sec. III might take them (ForceVariant): per variant
// the particles with >= 2 counted contacts, sum |F_2|/|F_1|, sum cos, sum |F_1|, sum |F_2| (5 each).
inline constexpr std::size_t force_variants = 52;
inline constexpr std::size_t contact_stress = 72;// sum r_ij,a F_ij,b, branch part in bin (9)
inline constexpr std::size_t dissipation = 81;// power: normal, tangential dashpot, slip, released (4)
inline constexpr std::size_t collisions = 85;// new contacts, at the contact point
inline constexpr std::size_t wn = 86;       // their w_n histogram (kRawBins + 1)
// Each sample's own bin mean (over all ranks: ChuteStatistics::merge_sample), with that sample's
// M = sum w m, P = sum w m u, W = sum w m omega, Q = sum w m eta, S = sum (w m)^2: sum over samples
// of P_a P_b / M (6, Sym), W_a W_b / M (6), P_a Q / M (3), W_a Q / M (3), Q^2 / M (1), S / M (1,
// the degrees of freedom the sample's mean takes). The fluctuations about the production's mean
// profile (Eq. 5) count a bin's motion as a whole from sample to sample; these give them about
// each sample's own mean (Profiles::temperature_own).
inline constexpr std::size_t own_mean = wn + kRawBins + 1;
inline constexpr std::size_t own_mean_fields = 20;
// The spin balance (Fig. 16's Omega_z against the material rotation): sum w m u_y omega_a, what
// the particles carry of spin across planes y = const (3), and sum w tau_a, the contacts' torque
// on them (3). Equal spheres' contact torques are equal on both (pair_forces.hpp), so a contact
// moves no spin from one to the other: in a steady flow d/dy of the carried flux is the torque.
inline constexpr std::size_t spin_flux = own_mean + own_mean_fields;
inline constexpr std::size_t torque = spin_flux + 3;
inline constexpr std::size_t count = torque + 3;
}  // namespace field

// Whole-bed sums, after the bins.
namespace bed {
inline constexpr std::size_t gravity = 0;      // sum m g.u over the flowing particles
inline constexpr std::size_t dissipation = 1;  // power of every contact: the 4 channels
inline constexpr std::size_t count = 5;
}  // namespace bed

class BinSums {
 public:
  BinSums() = default;
  explicit BinSums(std::size_t bins) : bins_(bins), values_(bins * field::count + bed::count + 1, 0.0) {}

  std::size_t bins() const { return bins_; }
  double& at(std::size_t bin, std::size_t f) { return values_[bin * field::count + f]; }
  double at(std::size_t bin, std::size_t f) const { return values_[bin * field::count + f]; }
  double& whole_bed(std::size_t f) { return values_[bins_ * field::count + f]; }
  double whole_bed(std::size_t f) const { return values_[bins_ * field::count + f]; }
  double& samples() { return values_.back(); }
  double samples() const { return values_.back(); }

  std::vector<double>& values() { return values_; }
  const std::vector<double>& values() const { return values_; }

  BinSums& operator+=(const BinSums& other) {
    for (std::size_t k = 0; k < values_.size(); ++k) values_[k] += other.values_[k];
    return *this;
  }

 private:
  std::size_t bins_ = 0;
  std::vector<double> values_;
};

}  // namespace bagnold::diagnostics
