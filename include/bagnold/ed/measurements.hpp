// SPDX-License-Identifier: MIT
// The averages of a shear-box run, block by block (the averaging stage is cut into blocks; errors
// come from the spread of the block values, as the paper's 4 intervals).
//
// Collision part, from every collision of the block:
//   ν = C/(N Δt), collisions per particle and time, each collision counted once (Eq. 6, Table III);
//   collision_rate = 2ν (counted once per partner, as Enskog's ν_E);
//   σ_c = (1/(V Δt)) Σ r_ij ⊗ J, r_ij = r_i − r_j at contact, J the impulse on i;
//   D = energy dissipated/(V Δt); Q6 over the collision normals (Eqs. 3–4); f(w_n) (Eqs. 7–10).
// Snapshot part, from all particles at fixed time intervals, u' = v − γ̇ (y − L/2) e_x the velocity
// relative to the streaming flow and Ω = ⟨ω⟩:
//   σ_k = (N/V) ⟨m u' ⊗ u'⟩;  T_tr = m⟨u'²⟩/3;  T = [m⟨u'²⟩ + I⟨(ω − Ω)²⟩]/6 (Eq. 5).
// σ is a pressure tensor, positive in compression (pressure = tr σ/3), so under u_x = γ̇ y the shear
// stress σ_xy is negative and σ_xy/σ_yy = −tan θ as in Eq. 2.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bagnold/core/vec3.hpp"
#include "bagnold/ed/bond_order.hpp"
#include "bagnold/ed/box_state.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/wn_distribution.hpp"

namespace bagnold::ed {

struct Block {
  explicit Block(double wn_unit) : wn(wn_unit) {}
  double t_begin = 0.0, t_end = 0.0;
  std::uint64_t collisions = 0;
  std::array<double, 9> virial{};  // Σ r_ij ⊗ J, row-major
  double dissipated = 0.0;
  BondOrder bonds;
  WnDistribution wn;
  std::uint64_t samples = 0;
  std::array<double, 9> kinetic{};  // Σ over samples of (1/N) Σ_i m u' ⊗ u'
  Vec3 spin_mean, spin_variance;    // Σ over samples of Ω and of ⟨(ω − Ω)²⟩ by component
  // As the chute's T_own (docs/outputs.md): about each sample's own mean in each layer of about
  // 1 d in y, the chute's bins, Σ over samples of Σ_layers Σ_i m (u' − ū)⊗(u' − ū) / Σ_layers
  // (N_layer − 1), and the same of (ω − ω̄)² by component. NaN: a block saved before it was kept.
  std::array<double, 9> kinetic_own{};
  Vec3 spin_variance_own;

  // Appends the block that followed this one: the sums add, the span runs to its end.
  void merge(const Block& later);
};

class ShearBoxRecorder : public CollisionObserver {
 public:
  // wn_unit: the velocity unit of the f(w_n) bins (wn_distribution.hpp).
  explicit ShearBoxRecorder(double wn_unit) : wn_unit_(wn_unit) {}
  // Continues the blocks of a saved run, the last one open.
  ShearBoxRecorder(double wn_unit, std::vector<Block> blocks) : wn_unit_(wn_unit), blocks_(std::move(blocks)) {}
  double wn_unit() const { return wn_unit_; }

  void begin_block(double time);
  void end_block(double time);
  void on_collision(const CollisionRecord& record) override;
  void sample(const Engine& engine);
  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  double wn_unit_;
  std::vector<Block> blocks_;
};

struct BoxDescription {
  std::size_t particles = 0;
  double length = 0.0, shear_rate = 0.0;
};

// Named values of one block (the bulk names of DESIGN.md's summary.json). Quantities scaled by γ̇
// (T_star, B_ij, nu_star, omega_ratio) are left out when γ̇ = 0.
std::vector<std::pair<std::string, double>> block_values(const Block& block, const BoxDescription& box);

// Temperature of Eq. 5 over a block.
double block_temperature(const Block& block);
// Eq. 5 from kinetic_own and spin_variance_own.
double block_temperature_own(const Block& block);
// The layers of kinetic_own: as many as whole diameters fit in the box's side.
std::size_t own_mean_layers(double length);

// The block's point of the steady-state series (box_state.hpp): translational T, pressure and
// collision rate as block_values names them, and the simulated time per collision. A block without
// duration (a stopped clock) gives an infinite rate and τ = 0.
SeriesPoint series_point(const Block& block, const BoxDescription& box);

}  // namespace bagnold::ed
