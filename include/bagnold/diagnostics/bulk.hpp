// SPDX-License-Identifier: MIT
// Bulk values (summary.json "bulk"): the bins whose centres lie in the bulk range
// (diagnostics.bulk, default 5 <= y/d <= 35, the paper's central 30 layers). Particle statistics
// (coordination, Z_n, force ratio and cosine, Q6) are pooled over the particles of those bins;
// ratios that involve the local strain rate (T*, D*, B_ij, tan theta, Omega_z/gammadot, nu*,
// anisotropy) are formed per bin and then averaged over the bins; phi is the bin mean and
// phi_spread the standard deviation over the bins (Sec. VI).
//
// Each value is {"mean", "err"}: mean from all samples, err = one sample standard deviation
// (n - 1) of the values of the closed blocks; null with fewer than 2 blocks. The paper's bars
// (4 equal production intervals) have length 2 standard deviations: mean +- err is its bar.
#pragma once

#include <array>
#include <functional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "bagnold/diagnostics/chute_statistics.hpp"
#include "bagnold/diagnostics/profiles.hpp"

namespace bagnold::diagnostics {

// The order of bulk_values(); "Z0".."Z3plus" and "aniso_*" are grouped in the JSON.
inline constexpr std::array<std::string_view, 28> kBulkNames = {
    "phi", "phi_spread", "coordination", "Z0", "Z1", "Z2", "Z3plus", "force_ratio",
    "force_cosine", "q6", "T_star", "D_star", "B_xx", "B_yy", "B_zz", "B_xy",
    "tan_theta_measured", "omega_ratio", "nu_star", "collision_rate_star",
    "aniso_u_x", "aniso_u_y", "aniso_u_z", "aniso_omega_x", "aniso_omega_y", "aniso_omega_z", "T_star_own",
    "D_star_own"};

// The position of a name in kBulkNames (kBulkNames.size() if absent).
std::size_t bulk_index(std::string_view name);

// Bins [first, last) of the bulk range.
std::array<std::size_t, 2> bulk_bins(const BinSpec& bins, const std::array<double, 2>& range);

// The bulk values of one set of samples, in the order of kBulkNames.
//   T* = T/(m gammadot^2 d^2), D* = D d^4/(m (T/m)^{3/2})                 (Sec. IV, Fig. 12)
//   T_star_own, D_star_own: T* and D* with T about each sample's own bin mean
//          (Profiles::temperature_own), not the production's mean profile: without the bins'
//          motion as a whole, which grows as the box shrinks
//   B_ij = -sigma_ij/(d gammadot^2)                                     (Eq. 12, from the
//          pressure tensor -sigma: normal coefficients positive in compression, B_xy < 0 for
//          gammadot > 0, the same convention as the event-driven engine: tan theta = -B_xy/B_yy)
//   tan_theta_measured = -sigma_yx/sigma_yy                             (Eq. 2)
//   omega_ratio = Omega_z / gammadot (-1/2 expected, Fig. 16)
//   nu_star = nu/gammadot, nu = collisions/(N t) each collision counted once (Eq. 6, Table III)
//   collision_rate_star = 2 nu / gammadot: each collision counted for both partners
std::vector<double> bulk_values(const BinSums& sums, const BinSpec& bins, double dt,
                                const std::array<double, 2>& range);

struct BulkStatistic {
  double mean = 0.0;
  double err = 0.0;  // NaN when there are fewer than 2 closed blocks
};

// Values of one set of samples: its sums and the series samples [first, last] it spans.
using SampleValues = std::function<std::vector<double>(const BinSums& sums, std::size_t first, std::size_t last)>;

// Each of values()' numbers with its mean from all samples and its err from the closed blocks.
std::vector<BulkStatistic> over_blocks(const Reduced& r, const SampleValues& values);

// over_blocks() of bulk_values().
std::vector<BulkStatistic> bulk_statistics(const Reduced& r);

// The sample standard deviation of the block values (NaN for fewer than 2 finite ones).
double block_error(const std::vector<double>& values);

// summary.json "error_convention".
inline constexpr const char* kErrorConvention =
    "err = one standard deviation of the block means (the paper's bar is mean ± err)";

// The summary.json "bulk" block: every value of kBulkNames as {"mean", "err"}, Z as a list of
// 4 and the anisotropy ratios as an object (u_x, u_y, u_z, omega_x, omega_y, omega_z).
nlohmann::json bulk_json(const Reduced& r);

// summary.json "force_variants": the force ratio and cosine of Sec. III in the readings of
// ForceVariant (bin_sums.hpp), pooled over the bulk's particles, each {"mean", "err"}: ratio
// <|F_2|/|F_1|>, cosine, ratio_of_means <|F_2|>/<|F_1|>, multi, the fraction of particles
// with >= 2 counted contacts, and ratio_over_all, cosine_over_all: the same sums over all the
// bulk's flowing particles, a particle with fewer than 2 contacts counting 0 (= ratio x multi).
// bulk.force_ratio and bulk.force_cosine are "total_force".
nlohmann::json force_variants_json(const Reduced& r);

// How the bulk values were taken: bulk range, bins in it, bin width, base top, samples, blocks.
nlohmann::json sampling_json(const Reduced& r);

// True once at least 4 blocks are closed and err <= rel |mean| for phi, coordination, T_star,
// B_xx, B_yy, B_zz, B_xy, tan_theta_measured and nu_star (diagnostics.stop_at_rel_error).
bool converged(const Reduced& r, double rel);

}  // namespace bagnold::diagnostics
