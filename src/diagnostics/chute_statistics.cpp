// SPDX-License-Identifier: MIT
#include "bagnold/diagnostics/chute_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace bagnold::diagnostics {

namespace {

struct PackedCounts {
  std::size_t blocks, series;
};

// The counts that open pack()'s layout, if `in` is that layout with blocks of per_block values.
// They are checked as doubles first: casting a NaN or a huge value to an integer is undefined.
std::optional<PackedCounts> packed_counts(const std::vector<double>& in, std::size_t per_block) {
  const auto count = [&](double v) { return v >= 0.0 && v <= static_cast<double>(in.size()) && v == std::floor(v); };
  if (in.size() < 2 || !count(in[0]) || !count(in[1])) return std::nullopt;
  const PackedCounts n{static_cast<std::size_t>(in[0]), static_cast<std::size_t>(in[1])};
  if (in.size() != 2 + n.blocks + per_block * (n.blocks + 1) + 4 * n.series) return std::nullopt;
  for (std::size_t b = 0; b < n.blocks; ++b) {
    const double end = in[2 + b], previous = b == 0 ? 0.0 : in[1 + b];
    if (!count(end) || end < previous || end > in[1]) return std::nullopt;
  }
  return n;
}

}  // namespace

ChuteStatistics::ChuteStatistics(const config::Scene& scene, const BinSpec& bins)
    : bins_(bins), dt_(scene.resolved.dt), bulk_(scene.diagnostics.bulk), open_(bins.count) {
  if (bins.count == 0 || !(bins.width > 0.0)) throw std::invalid_argument("diagnostics: no height bins");
}

void ChuteStatistics::begin_sample(const dem::State& state) {
  if (!sample_.empty()) throw std::logic_error("ChuteStatistics: a sample ended without merge_sample()");
  state_ = &state;
  scratch_ready_ = false;
  sample_.assign(bins_.count * kSampleMoments, 0.0);
}

void ChuteStatistics::LargestTwo::add(const Vec3& force) {
  ++contacts;
  const double magnitude = norm(force);
  if (magnitude > f1) {
    f2 = f1;
    f2_vec = f1_vec;
    f1 = magnitude;
    f1_vec = force;
  } else if (magnitude > f2) {
    f2 = magnitude;
    f2_vec = force;
  }
}

void ChuteStatistics::add_particle_contact(std::size_t k, const Vec3& force, double f_n, const Vec3& normal,
                                           bool with_base, const Harmonics6& y) {
  Scratch& s = scratch_[k];
  ++s.contacts;
  for (std::size_t m = 0; m < y.size(); ++m) s.q[m] += y[m];
  s.forces.add(force);
  s.variants[total_force].add(force);
  s.variants[normal_force].add(f_n * normal);
  if (!with_base) s.variants[flowing_contacts].add(force);
  if (f_n > 0.0) s.variants[compressive_contacts].add(force);
}

void ChuteStatistics::contact(std::size_t i, std::size_t j, const Vec3& r_ij,
                              const contact::PairGeometry& g, const contact::PairForce& f,
                              bool is_new) {
  const Particles& p = state_->particles;
  if (!scratch_ready_) {
    scratch_.assign(p.n_owned, Scratch{});
    scratch_ready_ = true;
  }
  const bool j_owned = j < p.n_owned;
  const bool j_local = j_owned || p.ghost_source[j] >= 0;
  const std::size_t j_source = j_owned ? j : static_cast<std::size_t>(p.ghost_source[j]);
  const double weight = j_local ? 1.0 : 0.5;

  const Vec3 force = f.f_n * g.n + f.f_t;  // on i (A3)
  const double y_i = p.position[i].y - bins_.y_base;
  const double y_j = y_i - r_ij.y;

  // Contact stress, sum r_ij F_ij over the part of the branch in each bin (the Irving-Kirkwood
  // line between the centres).
  const double rf[9] = {r_ij.x * force.x, r_ij.x * force.y, r_ij.x * force.z,
                        r_ij.y * force.x, r_ij.y * force.y, r_ij.y * force.z,
                        r_ij.z * force.x, r_ij.z * force.y, r_ij.z * force.z};
  for_each_segment_bin(bins_, y_j, y_i, [&](std::size_t b, double fraction) {
    for (std::size_t k = 0; k < 9; ++k) open_.at(b, field::contact_stress + k) += weight * fraction * rf[k];
  });

  open_.whole_bed(bed::dissipation + 0) += weight * f.power_normal;
  open_.whole_bed(bed::dissipation + 1) += weight * f.power_tangential;
  open_.whole_bed(bed::dissipation + 2) += weight * f.power_slip;
  const std::size_t b = bin_of(bins_, 0.5 * (y_i + y_j));  // the contact point
  if (b < bins_.count) {
    open_.at(b, field::dissipation + 0) += weight * f.power_normal;
    open_.at(b, field::dissipation + 1) += weight * f.power_tangential;
    open_.at(b, field::dissipation + 2) += weight * f.power_slip;
    if (is_new) {
      open_.at(b, field::collisions) += weight;
      const double w_n = std::max(0.0, -g.v_n);  // approach speed before contact (Sec. V)
      const auto slot = std::min(kRawBins, static_cast<std::size_t>(w_n / kRawWidth));
      open_.at(b, field::wn + slot) += weight;
    }
  }

  const Harmonics6 y = harmonics6(g.n);  // Eq. 4; the same for -n (l even)
  const bool with_base = p.frozen[i] || p.frozen[j];
  if (!p.frozen[i]) add_particle_contact(i, force, f.f_n, g.n, with_base, y);
  if (j_local && !p.frozen[j_source]) add_particle_contact(j_source, -1.0 * force, f.f_n, -1.0 * g.n, with_base, y);
}

// Counted on sampling steps only, as collisions are: a contact that ends at a sampling step ended
// within the last dt, so released / dt estimates the power lost this way without bias.
void ChuteStatistics::contact_ended(std::size_t i, std::size_t j, const Vec3& r_ij, double released) {
  if (released == 0.0) return;
  const Particles& p = state_->particles;
  const bool j_local = j < p.n_owned || p.ghost_source[j] >= 0;
  const double power = (j_local ? 1.0 : 0.5) * released / dt_;
  open_.whole_bed(bed::dissipation + 3) += power;
  const double y_i = p.position[i].y - bins_.y_base;
  const std::size_t b = bin_of(bins_, y_i - 0.5 * r_ij.y);
  if (b < bins_.count) open_.at(b, field::dissipation + 3) += power;
}

void ChuteStatistics::end_sample(const dem::State& state) {
  const Particles& p = state.particles;
  if (!scratch_ready_) scratch_.assign(p.n_owned, Scratch{});
  SeriesPoint point;
  point.time = state.time;
  double flowing = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (p.frozen[i]) continue;
    const Vec3 u = p.velocity[i], w = p.spin[i], tau = p.torque[i];
    const double y = p.position[i].y - bins_.y_base;
    flowing += 1.0;
    point.kinetic_energy += 0.5 * kMass * norm2(u) + 0.5 * kInertia * norm2(w);
    point.mass_flux += kMass * u.x;
    const double gravity_power = kMass * dot(state.gravity, u);
    open_.whole_bed(bed::gravity) += gravity_power;

    const double uu[6] = {u.x * u.x, u.y * u.y, u.z * u.z, u.x * u.y, u.x * u.z, u.y * u.z};
    const double ww[6] = {w.x * w.x, w.y * w.y, w.z * w.z, w.x * w.y, w.x * w.z, w.y * w.z};
    for_each_sphere_bin(bins_, y, [&](std::size_t b, double fraction) {
      const double mw = kMass * fraction;
      const double eta = y - bins_.centre(b);
      open_.at(b, field::mass) += mw;
      open_.at(b, field::eta) += mw * eta;
      open_.at(b, field::eta + 1) += mw * eta * eta;
      open_.at(b, field::gravity) += fraction * gravity_power;
      double* moments = &sample_[b * kSampleMoments];  // M, P, W, Q of this sample
      moments[0] += mw;
      moments[7] += mw * eta;
      moments[8] += mw * mw;
      for (int k = 0; k < 3; ++k) {
        moments[1 + k] += mw * u[k];
        moments[4 + k] += mw * w[k];
        open_.at(b, field::momentum + k) += mw * u[k];
        open_.at(b, field::spin + k) += mw * w[k];
        open_.at(b, field::momentum_eta + k) += mw * u[k] * eta;
        open_.at(b, field::spin_eta + k) += mw * w[k] * eta;
        open_.at(b, field::spin_flux + k) += mw * u.y * w[k];
        open_.at(b, field::torque + k) += fraction * tau[k];
      }
      for (int k = 0; k < 6; ++k) {
        open_.at(b, field::velocity2 + k) += mw * uu[k];
        open_.at(b, field::spin2 + k) += mw * ww[k];
      }
    });

    const std::size_t b = bin_of(bins_, y);
    if (b == bins_.count) continue;
    const Scratch& s = scratch_[i];
    open_.at(b, field::particles) += 1.0;
    open_.at(b, field::contacts) += s.contacts;
    open_.at(b, field::z + std::min(s.contacts, 3)) += 1.0;
    if (s.contacts >= 2) {
      const LargestTwo& f = s.forces;
      open_.at(b, field::multi) += 1.0;
      open_.at(b, field::force_ratio) += f.f1 > 0.0 ? f.f2 / f.f1 : 0.0;  // Sec. III.A, Fig. 5
      if (f.f2 > 0.0) open_.at(b, field::force_cosine) += dot(f.f1_vec, f.f2_vec) / (f.f1 * f.f2);  // Fig. 8
    }
    for (std::size_t v = 0; v < kForceVariants; ++v) {
      const LargestTwo& f = s.variants[v];
      if (f.contacts < 2) continue;
      const std::size_t at = field::force_variants + kForceVariantFields * v;
      open_.at(b, at) += 1.0;
      open_.at(b, at + 1) += f.f1 > 0.0 ? f.f2 / f.f1 : 0.0;
      if (f.f2 > 0.0) open_.at(b, at + 2) += dot(f.f1_vec, f.f2_vec) / (f.f1 * f.f2);
      open_.at(b, at + 3) += f.f1;
      open_.at(b, at + 4) += f.f2;
    }
    if (s.contacts >= 1) {
      open_.at(b, field::q6_particles) += 1.0;
      for (std::size_t m = 0; m < s.q.size(); ++m) open_.at(b, field::q6 + m) += s.q[m] / s.contacts;
    }
  }
  point.mass_flux /= bins_.lx * bins_.lz;
  open_.samples() += 1.0;
  series_.push_back(point);
  flowing_.push_back(flowing);
  state_ = nullptr;
  scratch_ready_ = false;
}

void ChuteStatistics::merge_sample(const SumAll& sum_all) {
  std::vector<double> all = sample_;
  sum_all(all);
  for (std::size_t b = 0; b < bins_.count; ++b) {
    const double* g = &all[b * kSampleMoments];
    const double mine = sample_[b * kSampleMoments];
    if (!(g[0] > 0.0) || mine == 0.0) continue;
    // The bin's terms, from its sums over all ranks, shared by mass: summed over ranks they are
    // the terms once, whatever the decomposition.
    const double share = mine / g[0];
    const double *p = g + 1, *w = g + 4, q = g[7];
    static constexpr int kA[6] = {0, 1, 2, 0, 0, 1}, kB[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      open_.at(b, field::own_mean + k) += share * p[kA[k]] * p[kB[k]] / g[0];
      open_.at(b, field::own_mean + 6 + k) += share * w[kA[k]] * w[kB[k]] / g[0];
    }
    for (int k = 0; k < 3; ++k) {
      open_.at(b, field::own_mean + 12 + k) += share * p[k] * q / g[0];
      open_.at(b, field::own_mean + 15 + k) += share * w[k] * q / g[0];
    }
    open_.at(b, field::own_mean + 18) += share * q * q / g[0];
    open_.at(b, field::own_mean + 19) += share * g[8] / g[0];
  }
  sample_.clear();
}

void ChuteStatistics::close_block() {
  blocks_.push_back(open_);
  open_ = BinSums(bins_.count);
  block_ends_.push_back(series_.size());
}

std::vector<double> ChuteStatistics::pack() const {
  // [blocks, series length, block ends..., each block's sums..., open sums, (t, ke, flux, n)...]
  std::vector<double> out{static_cast<double>(blocks_.size()), static_cast<double>(series_.size())};
  for (std::size_t e : block_ends_) out.push_back(static_cast<double>(e));
  for (const BinSums& b : blocks_) out.insert(out.end(), b.values().begin(), b.values().end());
  out.insert(out.end(), open_.values().begin(), open_.values().end());
  for (std::size_t k = 0; k < series_.size(); ++k) {
    out.insert(out.end(), {series_[k].time, series_[k].kinetic_energy, series_[k].mass_flux, flowing_[k]});
  }
  return out;
}

namespace {

// packed, of n_blocks closed blocks with old_fields sums per bin, laid out with field::count, NaN
// in the sums it lacks.
void widen(std::vector<double>& packed, std::size_t bins, std::size_t old_fields, std::size_t n_blocks) {
  const std::size_t block = BinSums(bins).values().size();
  std::vector<double> out(packed.begin(), packed.begin() + static_cast<std::ptrdiff_t>(2 + n_blocks));
  auto it = packed.begin() + static_cast<std::ptrdiff_t>(2 + n_blocks);
  for (std::size_t k = 0; k <= n_blocks; ++k) {
    std::vector<double> widened(block, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t b = 0; b < bins; ++b, it += static_cast<std::ptrdiff_t>(old_fields))
      std::copy(it, it + static_cast<std::ptrdiff_t>(old_fields), widened.begin() + static_cast<std::ptrdiff_t>(b * field::count));
    std::copy(it, it + static_cast<std::ptrdiff_t>(bed::count + 1), widened.end() - static_cast<std::ptrdiff_t>(bed::count + 1));
    it += static_cast<std::ptrdiff_t>(bed::count + 1);
    out.insert(out.end(), widened.begin(), widened.end());
  }
  out.insert(out.end(), it, packed.end());
  packed = std::move(out);
}

}  // namespace

std::size_t widen_packed_statistics(std::vector<double>& packed, std::size_t bins) {
  if (packed_counts(packed, BinSums(bins).values().size())) return 0;
  for (const std::size_t fields : {field::spin_flux, field::own_mean}) {  // each bin's sums cut there
    if (const std::optional<PackedCounts> counts = packed_counts(packed, bins * fields + bed::count + 1)) {
      widen(packed, bins, fields, counts->blocks);
      return fields;
    }
  }
  return 0;
}

bool ChuteStatistics::unpack(const std::vector<double>& in) {
  const std::size_t per_block = open_.values().size();
  const std::optional<PackedCounts> counts = packed_counts(in, per_block);
  if (!counts) return false;
  const std::size_t n_blocks = counts->blocks, n_series = counts->series;
  auto it = in.begin() + 2;
  block_ends_.assign(it, it + static_cast<std::ptrdiff_t>(n_blocks));
  it += static_cast<std::ptrdiff_t>(n_blocks);
  blocks_.assign(n_blocks, BinSums(bins_.count));
  for (BinSums& b : blocks_) {
    std::copy(it, it + static_cast<std::ptrdiff_t>(per_block), b.values().begin());
    it += static_cast<std::ptrdiff_t>(per_block);
  }
  std::copy(it, it + static_cast<std::ptrdiff_t>(per_block), open_.values().begin());
  it += static_cast<std::ptrdiff_t>(per_block);
  series_.resize(n_series);
  flowing_.resize(n_series);
  for (std::size_t k = 0; k < n_series; ++k, it += 4) {
    series_[k] = {it[0], it[1], it[2]};
    flowing_[k] = it[3];
  }
  return true;
}

Reduced ChuteStatistics::reduce(const SumAll& sum_all) const {
  if (!sample_.empty()) throw std::logic_error("ChuteStatistics: a sample ended without merge_sample()");
  const std::size_t per_block = open_.values().size();
  const std::size_t n = series_.size();
  std::vector<double> flat;
  flat.reserve(per_block * (blocks_.size() + 1) + 3 * n);
  for (const BinSums& s : blocks_) flat.insert(flat.end(), s.values().begin(), s.values().end());
  flat.insert(flat.end(), open_.values().begin(), open_.values().end());
  for (std::size_t k = 0; k < n; ++k) {
    flat.push_back(series_[k].kinetic_energy);
    flat.push_back(series_[k].mass_flux);
    flat.push_back(flowing_[k]);
  }
  sum_all(flat);

  Reduced r;
  r.bins = bins_;
  r.dt = dt_;
  r.bulk = bulk_;
  r.block_ends = block_ends_;
  auto next = flat.begin();
  // Every rank takes the same samples: the count is this rank's, not the sum.
  auto take = [&](BinSums& s, const BinSums& local) {
    s = BinSums(bins_.count);
    std::copy(next, next + static_cast<std::ptrdiff_t>(per_block), s.values().begin());
    s.samples() = local.samples();
    next += static_cast<std::ptrdiff_t>(per_block);
  };
  r.blocks.resize(blocks_.size());
  for (std::size_t k = 0; k < blocks_.size(); ++k) take(r.blocks[k], blocks_[k]);
  take(r.open, open_);
  r.series.resize(n);
  for (std::size_t k = 0; k < n; ++k, next += 3) {
    const double flowing = next[2];
    r.series[k] = {series_[k].time, flowing > 0.0 ? next[0] / flowing : 0.0, next[1]};
    r.flowing = flowing;
  }
  return r;
}

BinSums Reduced::total() const {
  BinSums sum = open;
  for (const BinSums& s : blocks) sum += s;
  return sum;
}

}  // namespace bagnold::diagnostics
