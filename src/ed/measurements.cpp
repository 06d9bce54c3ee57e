// SPDX-License-Identifier: MIT
#include "bagnold/ed/measurements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "bagnold/core/particles.hpp"

namespace bagnold::ed {

std::size_t own_mean_layers(double length) { return std::max<std::size_t>(1, static_cast<std::size_t>(length / kDiameter)); }

namespace {

// Sums by layer of about 1 d in y, for the temperature about each sample's own layer mean, as the
// chute's T_own: Σ (u − ū)⊗(u − ū) = Σ u⊗u − N ū⊗ū, each layer's mean taking one degree of
// freedom, so that thermal motion alone gives T_own = T.
class LayerSums {
 public:
  explicit LayerSums(double length)
      : length_(length), layers_(own_mean_layers(length)), count_(layers_), uu_(9 * layers_), ww_(3 * layers_),
        u_(layers_), w_(layers_) {}

  void add(double y, const Vec3& u, const Vec3& w) {
    const double wrapped = y - length_ * std::floor(y / length_);
    const std::size_t l = std::min(layers_ - 1, static_cast<std::size_t>(wrapped / length_ * static_cast<double>(layers_)));
    count_[l] += 1.0;
    u_[l] += u;
    w_[l] += w;
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) uu_[9 * l + 3 * a + c] += u[a] * u[c];
      ww_[3 * l + a] += w[a] * w[a];
    }
  }

  // Adds this sample's kinetic_own and spin_variance_own to the block.
  void into(Block& b) const {
    std::array<double, 9> own{};
    std::array<double, 3> spin_own{};
    double dof = 0.0;
    for (std::size_t l = 0; l < layers_; ++l) {
      if (count_[l] == 0.0) continue;
      dof += count_[l] - 1.0;
      const Vec3 um = (1.0 / count_[l]) * u_[l], wm = (1.0 / count_[l]) * w_[l];
      for (int a = 0; a < 3; ++a) {
        for (int c = 0; c < 3; ++c) own[3 * a + c] += kMass * (uu_[9 * l + 3 * a + c] - count_[l] * um[a] * um[c]);
        spin_own[a] += ww_[3 * l + a] - count_[l] * wm[a] * wm[a];
      }
    }
    for (int k = 0; k < 9; ++k) b.kinetic_own[k] += own[k] / dof;
    b.spin_variance_own += (1.0 / dof) * Vec3{spin_own[0], spin_own[1], spin_own[2]};
  }

 private:
  double length_;
  std::size_t layers_;
  std::vector<double> count_, uu_, ww_;
  std::vector<Vec3> u_, w_;
};

// Eq. 5 from a block's sums of m u'⊗u' and (ω − ω̄)² over its samples.
double eq5_temperature(const std::array<double, 9>& kinetic, const Vec3& spin_variance, std::uint64_t samples) {
  const double s = 1.0 / static_cast<double>(samples);
  const double translational = (kinetic[0] + kinetic[4] + kinetic[8]) * s;  // m⟨u'²⟩
  const double rotational = kInertia * (spin_variance.x + spin_variance.y + spin_variance.z) * s;
  return (translational + rotational) / 6.0;
}

}  // namespace

void ShearBoxRecorder::begin_block(double time) {
  blocks_.emplace_back(wn_unit_);
  blocks_.back().t_begin = time;
}

void ShearBoxRecorder::end_block(double time) {
  if (blocks_.empty()) throw std::logic_error("ShearBoxRecorder: end_block without begin_block");
  blocks_.back().t_end = time;
}

void ShearBoxRecorder::on_collision(const CollisionRecord& record) {
  Block& b = blocks_.back();
  ++b.collisions;
  const Vec3& r = record.separation;
  const Vec3& j = record.outcome.impulse;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) b.virial[3 * a + c] += r[a] * j[c];  // σ_c = Σ r_ij ⊗ J/(V Δt)
  b.dissipated += record.outcome.dissipated;
  b.bonds.add((1.0 / std::sqrt(norm2(r))) * r);
  b.wn.add(record.outcome.normal_speed);
}

void ShearBoxRecorder::sample(const Engine& engine) {
  Block& b = blocks_.back();
  const std::size_t n = engine.size();
  std::array<double, 9> uu{};
  Vec3 w_sum, w2_sum;
  LayerSums layers(engine.length());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = engine.peculiar_velocity(i);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) uu[3 * a + c] += kMass * u[a] * u[c];
    const Vec3 w = engine.spin(i);
    w_sum += w;
    w2_sum += Vec3{w.x * w.x, w.y * w.y, w.z * w.z};
    layers.add(engine.position(i).y, u, w);
  }
  const double inv = 1.0 / static_cast<double>(n);
  for (int k = 0; k < 9; ++k) b.kinetic[k] += uu[k] * inv;
  const Vec3 omega = inv * w_sum;
  b.spin_mean += omega;
  b.spin_variance += Vec3{w2_sum.x * inv - omega.x * omega.x, w2_sum.y * inv - omega.y * omega.y,
                          w2_sum.z * inv - omega.z * omega.z};
  layers.into(b);
  ++b.samples;
}

void Block::merge(const Block& later) {
  t_end = later.t_end;
  collisions += later.collisions;
  for (int k = 0; k < 9; ++k) virial[k] += later.virial[k], kinetic[k] += later.kinetic[k];
  dissipated += later.dissipated;
  bonds.merge(later.bonds);
  wn.merge(later.wn);
  samples += later.samples;
  spin_mean += later.spin_mean;
  spin_variance += later.spin_variance;
  for (int k = 0; k < 9; ++k) kinetic_own[k] += later.kinetic_own[k];
  spin_variance_own += later.spin_variance_own;
}

SeriesPoint series_point(const Block& b, const BoxDescription& box) {
  if (b.samples == 0) throw std::logic_error("ed block without snapshots");
  const double n = static_cast<double>(box.particles);
  const double volume = std::pow(box.length, 3);
  const double duration = b.t_end - b.t_begin;
  const double collisions = static_cast<double>(b.collisions);
  const double kinetic = (b.kinetic[0] + b.kinetic[4] + b.kinetic[8]) / static_cast<double>(b.samples);
  const double virial = b.virial[0] + b.virial[4] + b.virial[8];
  SeriesPoint p;
  p.temperature = kinetic / 3.0;  // T_tr = m⟨u'²⟩/3
  if (duration > 0.0) {
    p.pressure = (n / volume * kinetic + virial / (volume * duration)) / 3.0;  // tr σ/3, σ = σ_k + σ_c
    p.collision_rate = 2.0 * collisions / (n * duration);                       // 2ν, ν of Eq. 6
  } else {
    p.pressure = p.collision_rate = std::numeric_limits<double>::infinity();
  }
  p.time_per_collision = collisions > 0.0 ? duration / collisions : std::numeric_limits<double>::infinity();
  return p;
}

double block_temperature(const Block& b) { return eq5_temperature(b.kinetic, b.spin_variance, b.samples); }

double block_temperature_own(const Block& b) { return eq5_temperature(b.kinetic_own, b.spin_variance_own, b.samples); }

std::vector<std::pair<std::string, double>> block_values(const Block& b, const BoxDescription& box) {
  if (b.samples == 0 || b.t_end <= b.t_begin)
    throw std::logic_error("ed block without snapshots or duration");
  const double n = static_cast<double>(box.particles);
  const double volume = std::pow(box.length, 3);
  const double duration = b.t_end - b.t_begin;
  const double s = 1.0 / static_cast<double>(b.samples);
  const double gamma = box.shear_rate;
  const bool sheared = gamma != 0.0;

  std::array<double, 9> sigma{};
  for (int k = 0; k < 9; ++k) sigma[k] = n / volume * b.kinetic[k] * s + b.virial[k] / (volume * duration);
  const double t_eq5 = block_temperature(b);
  const double translational = (b.kinetic[0] + b.kinetic[4] + b.kinetic[8]) * s;
  const double nu = static_cast<double>(b.collisions) / (n * duration);  // Eq. 6 convention
  const double dissipation = b.dissipated / (volume * duration);
  const Vec3 omega = s * b.spin_mean;
  const Vec3 spin_var = s * b.spin_variance;
  const WnFit fit = b.wn.fit(t_eq5);
  // σ_ij = B_ij (m/d³) d² γ̇² with m = d = 1 (Eq. 12).
  const double bagnold = sheared ? kDiameter / (kMass * gamma * gamma) : 0.0;

  std::vector<std::pair<std::string, double>> v;
  v.emplace_back("phi", n * std::numbers::pi / 6.0 * std::pow(kDiameter, 3) / volume);
  if (sheared) {
    v.emplace_back("T_star", t_eq5 / (kMass * gamma * gamma * kDiameter * kDiameter));
    v.emplace_back("T_star_own", block_temperature_own(b) / (kMass * gamma * gamma * kDiameter * kDiameter));
    v.emplace_back("B_xx", sigma[0] * bagnold);
    v.emplace_back("B_yy", sigma[4] * bagnold);
    v.emplace_back("B_zz", sigma[8] * bagnold);
    v.emplace_back("B_xy", sigma[1] * bagnold);
    // −σ_xy/σ_yy: the tan θ of the steady chute this state supports (Eq. 1–2, Fig. 21); per
    // block, so that its error is not inflated by B_xy and B_yy moving together.
    v.emplace_back("mu", -sigma[1] / sigma[4]);
    v.emplace_back("nu_star", nu / gamma);
    v.emplace_back("omega_ratio", omega.z / gamma);  // Fig. 16, expected −1/2
  }
  v.emplace_back("q6", b.bonds.q6());
  v.emplace_back("pressure", (sigma[0] + sigma[4] + sigma[8]) / 3.0);
  v.emplace_back("temperature", translational / 3.0);
  v.emplace_back("collision_rate", 2.0 * nu);
  // D* = D d⁴/(m (T/m)^(3/2)) (Figs. 12, 14)
  v.emplace_back("D_star", dissipation * std::pow(kDiameter, 4) / (kMass * std::pow(t_eq5 / kMass, 1.5)));
  // Fig. 15: ⟨(u_x − U)²⟩/T, ⟨u_y²⟩/T, ⟨u_z²⟩/T, I⟨ω_i²⟩/T (fluctuations about Ω), and their rotational mean
  v.emplace_back("anisotropy_xx", b.kinetic[0] * s / t_eq5);
  v.emplace_back("anisotropy_yy", b.kinetic[4] * s / t_eq5);
  v.emplace_back("anisotropy_zz", b.kinetic[8] * s / t_eq5);
  v.emplace_back("anisotropy_rot_x", kInertia * spin_var.x / t_eq5);
  v.emplace_back("anisotropy_rot_y", kInertia * spin_var.y / t_eq5);
  v.emplace_back("anisotropy_rot_z", kInertia * spin_var.z / t_eq5);
  v.emplace_back("anisotropy_rot", kInertia * (spin_var.x + spin_var.y + spin_var.z) / (3.0 * t_eq5));
  v.emplace_back("alpha", fit.alpha);  // Eq. 8
  v.emplace_back("T_wn", fit.t_wn);    // Eq. 9, in units of T
  v.emplace_back("C", fit.c);          // Eq. 7 least squares
  return v;
}

}  // namespace bagnold::ed
