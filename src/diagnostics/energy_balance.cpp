// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/energy_balance.hpp"

#include <cmath>
#include <limits>

#include "bagnold/diagnostics/bulk.hpp"
#include "bagnold/diagnostics/profiles.hpp"

namespace bagnold::diagnostics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio(double num, double den) { return den != 0.0 ? num / den : kNaN; }

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::vector<double> energy_balance_values(const BinSums& sums, const BinSpec& bins, double dt,
                                          const std::array<double, 2>& bulk, double storage) {
  const double per_area = sums.samples() > 0.0 ? 1.0 / (sums.samples() * bins.lx * bins.lz) : kNaN;
  std::vector<double> out;
  double bed_dissipation = 0.0;
  out.push_back(sums.whole_bed(bed::gravity) * per_area);
  for (std::size_t k = 0; k < kDissipationChannels; ++k) {
    out.push_back(sums.whole_bed(bed::dissipation + k) * per_area);
    bed_dissipation += out.back();
  }
  out.push_back(bed_dissipation);
  out.push_back(ratio(bed_dissipation, out[0]));
  out.push_back(storage);
  out.push_back(ratio(bed_dissipation, out[0] - storage));

  // Bulk: the profiles integrated over its bins (per volume x bin width = per area).
  const Profiles p = compute_profiles(sums, bins, dt);
  const auto [first, last] = bulk_bins(bins, bulk);
  double gravity = 0.0, shear = 0.0, dissipation = 0.0;
  std::array<double, kDissipationChannels> parts{};
  for (std::size_t b = first; b < last; ++b) {
    gravity += p.gravity_power[b] * bins.width;
    shear += p.sigma[b][3] * p.gammadot[b] * bins.width;  // sigma_yx dU/dy, the stress power
    for (std::size_t k = 0; k < kDissipationChannels; ++k) parts[k] += p.dissipation_parts[b][k] * bins.width;
  }
  for (double part : parts) dissipation += part;
  out.insert(out.end(), {gravity, shear});
  out.insert(out.end(), parts.begin(), parts.end());
  out.insert(out.end(), {dissipation, ratio(dissipation, gravity), ratio(dissipation, shear)});
  return out;
}

nlohmann::json energy_balance_json(const Reduced& r) {
  // dE/dt per unit base area over the samples [first, last] of the series.
  const auto storage = [&](std::size_t first, std::size_t last) {
    if (last <= first || last >= r.series.size()) return kNaN;
    const SeriesPoint &a = r.series[first], &b = r.series[last];
    return (b.kinetic_energy - a.kinetic_energy) * r.flowing / (r.bins.lx * r.bins.lz * (b.time - a.time));
  };
  const std::vector<BulkStatistic> stats = over_blocks(r, [&](const BinSums& s, std::size_t first, std::size_t last) {
    return energy_balance_values(s, r.bins, r.dt, r.bulk, storage(first, last));
  });
  auto entry = [&](std::size_t k) {
    return nlohmann::json{{"mean", number(stats[k].mean)}, {"err", number(stats[k].err)}};
  };
  auto channels = [&](std::size_t k) {
    return nlohmann::json{{"normal", entry(k)},   {"tangential", entry(k + 1)}, {"slip", entry(k + 2)},
                          {"released", entry(k + 3)}, {"total", entry(k + 4)}};
  };
  return {{"units", "power per unit base area [m g^(3/2) d^(-1/2)]"},
          {"bed",
           {{"gravity_work", entry(0)},
            {"dissipation", channels(1)},
            {"ratio", entry(6)},
            {"storage", entry(7)},
            {"ratio_with_storage", entry(8)}}},
          {"bulk",
           {{"gravity_work", entry(9)},
            {"shear_work", entry(10)},
            {"dissipation", channels(11)},
            {"ratio", entry(16)},
            {"ratio_to_shear_work", entry(17)}}},
          {"ratio", "dissipation / work of gravity: 1 over the whole bed in a steady flow; "
                    "ratio_with_storage = dissipation / (work of gravity - dE_kinetic/dt): 1 in any flow"}};
}

}  // namespace bagnold::diagnostics
