// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/profile_file.hpp"

#include "bagnold/diagnostics/bulk.hpp"
#include "bagnold/diagnostics/profiles.hpp"

namespace bagnold::diagnostics {

namespace {

template <std::size_t K>
std::vector<double> flatten(const std::vector<std::array<double, K>>& rows) {
  std::vector<double> out;
  out.reserve(rows.size() * K);
  for (const auto& row : rows) out.insert(out.end(), row.begin(), row.end());
  return out;
}

template <std::size_t K>
std::vector<double> column(const std::vector<std::array<double, K>>& rows, std::size_t k) {
  std::vector<double> out;
  for (const auto& row : rows) out.push_back(row[k]);
  return out;
}

}  // namespace

io::ProfileFile profile_file(const Reduced& r, const std::string& scene_toml) {
  const BinSums total = r.total();
  const Profiles p = compute_profiles(total, r.bins, r.dt);
  const std::size_t n = r.bins.count;
  io::ProfileFile file;
  auto add = [&](std::string name, std::vector<std::size_t> shape, std::vector<double> values,
                 std::string description) {
    file.datasets.push_back({std::move(name), std::move(shape), std::move(values), std::move(description)});
  };
  add("y", {n}, p.y, "bin centre, d above the top of the base");
  add("phi", {n}, p.phi, "volume fraction, exact sphere-slab volumes");
  add("U", {n}, column(p.velocity, 0), "mean flow velocity u_x, mass weighted");
  add("velocity", {n, 3}, flatten(p.velocity), "mean velocity, mass weighted");
  add("gammadot", {n}, p.gammadot, "dU/dy, central differences");
  add("spin", {n, 3}, flatten(p.spin), "mean angular velocity Omega");
  add("spin_flux", {n, 3}, flatten(p.spin_flux), "I n <u'_y omega'_a>: spin carried up across y = const, per area and time");
  add("torque", {n, 3}, flatten(p.torque), "contact torque per volume on the particles (steady: d spin_flux/dy)");
  add("T", {n}, p.temperature, "granular temperature of Eq. 5, translational + rotational");
  add("T_own", {n}, p.temperature_own,
      "T about each sample's own bin mean flow, not the production's mean profile (bins moving as a whole left out)");
  add("anisotropy", {n, 6}, flatten(p.anisotropy),
      "m<u'_x^2>/T, m<u'_y^2>/T, m<u'_z^2>/T, I<w'_x^2>/T, I<w'_y^2>/T, I<w'_z^2>/T (Fig. 15)");
  add("sigma", {n, 3, 3}, flatten(p.sigma),
      "stress, Cauchy sign (tension positive): sigma[a][b] = -(1/V)[sum m u'_a u'_b + sum r_ij,a F_ij,b]");
  add("sigma_kinetic", {n, 3, 3}, flatten(p.sigma_kinetic), "kinetic part of sigma");
  add("sigma_contact", {n, 3, 3}, flatten(p.sigma_contact), "contact part of sigma, branch split over bins");
  add("D", {n}, p.dissipation, "dissipation rate per volume, all contacts");
  add("dissipation_normal", {n}, column(p.dissipation_parts, 0), "normal dashpot");
  add("dissipation_tangential", {n}, column(p.dissipation_parts, 1), "tangential dashpot");
  add("dissipation_slip", {n}, column(p.dissipation_parts, 2), "Coulomb sliding: mu F_n x distance slid");
  add("dissipation_released", {n}, column(p.dissipation_parts, 3),
      "tangential spring energy dropped with the history of contacts that end");
  add("gravity_work", {n}, p.gravity_power, "rho g.u: work of gravity per volume and time");
  add("coordination", {n}, p.coordination, "contacts per flowing particle (centre in bin)");
  add("Z", {n, 4}, flatten(p.z), "fractions of particles with 0, 1, 2, >= 3 contacts");
  add("force_ratio", {n}, p.force_ratio, "<|F_2|/|F_1|> over particles with >= 2 contacts");
  add("force_cosine", {n}, p.force_cosine, "<F_1.F_2/(|F_1||F_2|)> over particles with >= 2 contacts");
  add("q6", {n}, p.q6, "Q6 of Eq. 3, Y_6m averaged over each particle's contacts, then particles and time");
  add("collision_frequency", {n}, p.collision_frequency,
      "nu: new contacts per particle per unit time, each collision counted once");
  add("number", {n}, p.number, "mean number of particles in the bin (volume weighted)");

  std::vector<double> scaled_edges(kScaledBins + 1), raw_edges(kRawBins + 1);
  for (std::size_t k = 0; k <= kScaledBins; ++k) scaled_edges[k] = k * (kScaledMax / kScaledBins);
  for (std::size_t k = 0; k <= kRawBins; ++k) raw_edges[k] = k * kRawWidth;
  const auto [first, last] = bulk_bins(r.bins, r.bulk);
  add("collisions/wn_edges", {kScaledBins + 1}, scaled_edges, "w_n / sqrt(T), T local (Eq. 5)");
  add("collisions/wn_histogram", {kScaledBins}, scaled_wn_density(total, p, first, last),
      "f(w_n / sqrt(T)) of Eq. 7 in the bulk: new contacts weighted by 1/w_n, unit area "
      "(Fig. 18 plots w_n / sqrt(2T))");
  add("collisions/raw_edges", {kRawBins + 1}, raw_edges, "precollisional approach speed w_n [sqrt(g d)]");
  std::vector<double> raw;
  raw.reserve(n * (kRawBins + 1));
  for (std::size_t b = 0; b < n; ++b)
    for (std::size_t k = 0; k <= kRawBins; ++k) raw.push_back(total.at(b, field::wn + k));
  add("collisions/raw_counts", {n, kRawBins + 1}, raw, "new contacts per bin and w_n bin; last = overflow");

  std::vector<double> time, energy, flux;
  for (const SeriesPoint& point : r.series) {
    time.push_back(point.time);
    energy.push_back(point.kinetic_energy);
    flux.push_back(point.mass_flux);
  }
  add("series/time", {time.size()}, time, "time of each production sample [sqrt(d/g)]");
  add("series/kinetic_energy", {energy.size()}, energy, "kinetic energy per flowing particle, with rotation [m g d]");
  add("series/mass_flux", {flux.size()}, flux, "sum m u_x / (lx lz) over the flowing particles");

  // Numbers as numbers, at full precision: readers compute with them.
  file.numbers = {{"y_origin", {r.bins.y_base}},
                  {"bin_width", {r.bins.width}},
                  {"bulk", {r.bulk[0], r.bulk[1]}},
                  {"samples", {static_cast<double>(total.samples())}},
                  {"blocks", {static_cast<double>(r.blocks.size())}}};
  file.attributes = {
      {"scene", scene_toml},
      {"units", "d = m = g = 1"},
      {"y_origin_is", "highest frozen-particle centre + d/2, in the lab frame; profiles' y is above it"},
      {"frame", "x flow, y normal to the base, z vorticity (across the flow)"},
      {"stress_sign", "Cauchy, tension positive (Eq. 1: d sigma_yx/dy = -rho g sin theta, "
                      "d sigma_yy/dy = rho g cos theta); row = plane normal, column = force"}};
  return file;
}

}  // namespace bagnold::diagnostics
