// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/bulk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bagnold::diagnostics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Mean and sample standard deviation of the finite values.
std::array<double, 2> mean_std(const std::vector<double>& values) {
  double sum = 0.0, n = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, n += 1.0;
  if (n == 0.0) return {kNaN, kNaN};
  const double mean = sum / n;
  double ss = 0.0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - mean) * (v - mean);
  return {mean, n > 1.0 ? std::sqrt(ss / (n - 1.0)) : kNaN};
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::size_t bulk_index(std::string_view name) {
  return static_cast<std::size_t>(std::find(kBulkNames.begin(), kBulkNames.end(), name) - kBulkNames.begin());
}

std::array<std::size_t, 2> bulk_bins(const BinSpec& bins, const std::array<double, 2>& range) {
  std::size_t first = bins.count, last = 0;
  for (std::size_t b = 0; b < bins.count; ++b) {
    const double y = bins.centre(b);
    if (y < range[0] || y > range[1]) continue;
    first = std::min(first, b);
    last = b + 1;
  }
  return first < last ? std::array<std::size_t, 2>{first, last} : std::array<std::size_t, 2>{0, 0};
}

std::vector<double> bulk_values(const BinSums& sums, const BinSpec& bins, double dt,
                                const std::array<double, 2>& range) {
  const Profiles p = compute_profiles(sums, bins, dt);
  const auto [first, last] = bulk_bins(bins, range);

  // Per-bin ratios, in kBulkNames order from T_star on.
  constexpr std::size_t kPerBinFirst = 10;
  std::vector<std::vector<double>> per_bin(kBulkNames.size() - kPerBinFirst);
  std::vector<double> phi;
  BinSums pooled(1);
  for (std::size_t b = first; b < last; ++b) {
    if (!(p.number[b] > 0.0)) continue;
    phi.push_back(p.phi[b]);
    for (std::size_t f = field::particles; f < field::contact_stress; ++f) pooled.at(0, f) += sums.at(b, f);
    const double g = p.gammadot[b], g2 = g * g, t = p.temperature[b];
    const Tensor& s = p.sigma[b];
    const double values[] = {
        t / g2,                              // T*, Sec. IV
        p.dissipation[b] / std::pow(t, 1.5),  // D*, Fig. 12
        -s[0] / g2, -s[4] / g2, -s[8] / g2,   // B_xx, B_yy, B_zz (Eq. 12)
        -s[3] / g2,                           // B_xy from sigma_yx
        -s[3] / s[4],                         // Eq. 2
        p.spin[b][2] / g,                     // Fig. 16
        p.collision_frequency[b] / g,         // Eq. 6
        2.0 * p.collision_frequency[b] / g,
        p.anisotropy[b][0], p.anisotropy[b][1], p.anisotropy[b][2],
        p.anisotropy[b][3], p.anisotropy[b][4], p.anisotropy[b][5],
        p.temperature_own[b] / g2,
        p.dissipation[b] / std::pow(p.temperature_own[b], 1.5)};
    for (std::size_t k = 0; k < per_bin.size(); ++k) per_bin[k].push_back(values[k]);
  }

  std::vector<double> out(kBulkNames.size(), kNaN);
  const auto [phi_mean, phi_spread] = mean_std(phi);
  out[0] = phi_mean;
  out[1] = phi_spread;
  // The pooled particle statistics through the per-bin formulas, as one bin.
  pooled.samples() = 1.0;
  const Profiles q = compute_profiles(pooled, BinSpec{0.0, 1.0, 1, 1.0, 1.0}, dt);
  out[2] = q.coordination[0];
  for (std::size_t k = 0; k < 4; ++k) out[3 + k] = q.z[0][k];
  out[7] = q.force_ratio[0];
  out[8] = q.force_cosine[0];
  out[9] = q.q6[0];
  for (std::size_t k = 0; k < per_bin.size(); ++k) out[kPerBinFirst + k] = mean_std(per_bin[k])[0];
  return out;
}

double block_error(const std::vector<double>& values) { return mean_std(values)[1]; }

std::vector<BulkStatistic> over_blocks(const Reduced& r, const SampleValues& values) {
  const std::size_t n = r.series.size();
  const std::vector<double> mean = values(r.total(), 0, n > 0 ? n - 1 : 0);
  std::vector<std::vector<double>> per_block(mean.size());
  std::size_t start = 0;
  for (std::size_t b = 0; b < r.blocks.size(); ++b) {
    const std::size_t end = r.block_ends[b];
    const std::vector<double> v = values(r.blocks[b], start, end > 0 ? end - 1 : 0);
    for (std::size_t k = 0; k < v.size(); ++k) per_block[k].push_back(v[k]);
    start = end;
  }
  std::vector<BulkStatistic> out(mean.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = {mean[k], block_error(per_block[k])};
  return out;
}

std::vector<BulkStatistic> bulk_statistics(const Reduced& r) {
  return over_blocks(r, [&r](const BinSums& s, std::size_t, std::size_t) { return bulk_values(s, r.bins, r.dt, r.bulk); });
}

nlohmann::json bulk_json(const Reduced& r) {
  const std::vector<BulkStatistic> stats = bulk_statistics(r);
  auto entry = [&](std::string_view name) {
    const BulkStatistic& s = stats[bulk_index(name)];
    return nlohmann::json{{"mean", number(s.mean)}, {"err", number(s.err)}};
  };
  nlohmann::json bulk = nlohmann::json::object();
  for (std::string_view name : kBulkNames) {
    if (name.starts_with("Z") || name.starts_with("aniso_")) continue;
    bulk[std::string(name)] = entry(name);
  }
  bulk["Z"] = {entry("Z0"), entry("Z1"), entry("Z2"), entry("Z3plus")};
  nlohmann::json anisotropy = nlohmann::json::object();
  for (std::string_view name : kBulkNames)
    if (name.starts_with("aniso_")) anisotropy[std::string(name.substr(6))] = entry(name);
  bulk["anisotropy"] = anisotropy;
  return bulk;
}

namespace {

// Per variant: ratio, cosine, ratio of means, fraction with >= 2 contacts, and the ratio and cosine
// summed over those particles but divided by all the bulk's particles (fewer contacts count 0).
std::vector<double> force_variant_values(const BinSums& sums, const BinSpec& bins, const std::array<double, 2>& range) {
  const auto [first, last] = bulk_bins(bins, range);
  std::vector<double> pooled(kForceVariants * kForceVariantFields, 0.0);
  double particles = 0.0;
  for (std::size_t b = first; b < last; ++b) {
    particles += sums.at(b, field::particles);
    for (std::size_t k = 0; k < pooled.size(); ++k) pooled[k] += sums.at(b, field::force_variants + k);
  }
  std::vector<double> out;
  for (std::size_t v = 0; v < kForceVariants; ++v) {
    const double* f = &pooled[kForceVariantFields * v];
    const double multi = f[0];
    out.insert(out.end(), {multi > 0.0 ? f[1] / multi : kNaN, multi > 0.0 ? f[2] / multi : kNaN,
                           f[3] > 0.0 ? f[4] / f[3] : kNaN, particles > 0.0 ? multi / particles : kNaN,
                           particles > 0.0 ? f[1] / particles : kNaN, particles > 0.0 ? f[2] / particles : kNaN});
  }
  return out;
}

}  // namespace

nlohmann::json force_variants_json(const Reduced& r) {
  const std::vector<BulkStatistic> stats =
      over_blocks(r, [&r](const BinSums& s, std::size_t, std::size_t) { return force_variant_values(s, r.bins, r.bulk); });
  static constexpr const char* kNames[kForceVariants] = {"total_force", "normal_force", "flowing_contacts",
                                                         "compressive_contacts"};
  static constexpr const char* kValues[] = {"ratio", "cosine", "ratio_of_means", "multi", "ratio_over_all",
                                            "cosine_over_all"};
  constexpr std::size_t values = std::size(kValues);
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t v = 0; v < kForceVariants; ++v)
    for (std::size_t k = 0; k < values; ++k) {
      const std::size_t at = values * v + k;
      out[kNames[v]][kValues[k]] = {{"mean", number(stats[at].mean)}, {"err", number(stats[at].err)}};
    }
  return out;
}

nlohmann::json sampling_json(const Reduced& r) {
  const auto [first, last] = bulk_bins(r.bins, r.bulk);
  return {{"bulk_range", {r.bulk[0], r.bulk[1]}}, {"bins_in_bulk", last - first},
          {"bin_width", r.bins.width},           {"y_base", r.bins.y_base},
          {"samples", r.total().samples()},      {"blocks", r.blocks.size()}};
}

bool converged(const Reduced& r, double rel) {
  if (r.blocks.size() < 4) return false;
  const std::vector<BulkStatistic> stats = bulk_statistics(r);
  for (std::string_view name : {"phi", "coordination", "T_star", "B_xx", "B_yy", "B_zz", "B_xy",
                                "tan_theta_measured", "nu_star"}) {
    const BulkStatistic& s = stats[bulk_index(name)];
    if (!(s.err <= rel * std::abs(s.mean))) return false;
  }
  return true;
}

}  // namespace bagnold::diagnostics
