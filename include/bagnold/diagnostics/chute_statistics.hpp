// SPDX-License-Identifier: MIT
// Height-binned statistics of a chute flow (Sec. III-VI), accumulated on sampling steps:
//
//   stats.begin_sample(state);  engine.step(&stats);  stats.end_sample(state);
//   stats.merge_sample(sum_all);  (collective)
//
// The engine reports every touching pair to contact() during the step; end_sample() then reads
// the particles (positions, velocities and spins of the same instant as the contacts). Other
// steps run without a sink and cost nothing here. Each rank sums its own particles and contacts;
// reduce() sums across ranks once, when results are written, through a callable the app gives
// (an MPI_Allreduce in place; the identity on one rank), so nothing here knows MPI. The one
// exception is merge_sample(): each sample's bin masses and momenta summed over ranks (9 numbers a
// bin), for the fluctuations about that sample's own bin mean (bin_sums.hpp field::own_mean).
//
// Contract with the halo: a pair (i, j) with j a periodic image of a particle of this rank
// (ghost_source[j] >= 0) is reported once and fills both particles' contact statistics. A pair
// whose j is a copy of another rank's particle (ghost_source[j] < 0) must be reported on both
// ranks: each rank fills its own particle's statistics and half of the pair sums.
//
// Collisions (new contacts, Sec. V) are counted on sampling steps only: a new contact at a
// sampling step is one that began within the last dt, so collisions / (samples dt) estimates the
// collision rate without bias in a stationary flow, and their precollisional velocities form the
// f(w_n) histogram.
//
// Blocks: the app calls close_block() at the end of each of the (4) equal production intervals;
// error bars are one standard deviation of the block values (bulk.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "bagnold/config/scene.hpp"
#include "bagnold/diagnostics/bin_sums.hpp"
#include "bagnold/diagnostics/bins.hpp"
#include "bagnold/diagnostics/q6.hpp"
#include "bagnold/dem/contact_sink.hpp"
#include "bagnold/dem/state.hpp"

namespace bagnold::diagnostics {

// Sums a vector element-wise over all ranks, in place.
using SumAll = std::function<void(std::vector<double>&)>;

// Whole-flow values of one sample, for the flow-state test (flow_state.hpp).
struct SeriesPoint {
  double time = 0.0;
  double kinetic_energy = 0.0;  // translational + rotational, per flowing particle [m g d]
  double mass_flux = 0.0;       // sum m u_x / (lx lz): mass flow rate per unit width [m/(d t)]
};

// Everything the outputs need, identical on every rank after reduce().
struct Reduced {
  BinSpec bins;
  double dt = 0.0;
  std::array<double, 2> bulk{};  // [y_lo, y_hi] of the bulk, in d above the base
  std::vector<BinSums> blocks;   // closed blocks
  BinSums open;                  // samples after the last close_block()
  std::vector<SeriesPoint> series;
  std::vector<std::size_t> block_ends;  // series index one past each closed block
  double flowing = 0.0;                 // flowing particles at the last sample

  BinSums total() const;  // all samples, closed blocks and open
};

// A pack() of an older layout, written before the sums from field::spin_flux on existed
// (bin_sums.hpp: the spin balance) or before those from field::own_mean on, laid out again for
// `bins` bins with the missing sums NaN: the samples before it have no spin balance (and no
// own-mean temperature), so a run continued from it reports none (null, NaN profiles), and
// nothing else changes. Returns the older layout's sums per bin (field::spin_flux or
// field::own_mean); 0, untouched, when `packed` is of no older layout.
std::size_t widen_packed_statistics(std::vector<double>& packed, std::size_t bins);

class ChuteStatistics final : public dem::ContactSink {
 public:
  ChuteStatistics(const config::Scene& scene, const BinSpec& bins);

  void begin_sample(const dem::State& state);
  void contact(std::size_t i, std::size_t j, const Vec3& r_ij, const contact::PairGeometry& g,
               const contact::PairForce& f, bool is_new) override;
  void contact_ended(std::size_t i, std::size_t j, const Vec3& r_ij, double released) override;
  void end_sample(const dem::State& state);
  // Collective: every rank calls it after end_sample(), with the same callable as reduce().
  void merge_sample(const SumAll& sum_all);
  void close_block();

  std::size_t samples() const { return series_.size(); }
  std::size_t closed_blocks() const { return blocks_.size(); }
  const BinSpec& bins() const { return bins_; }

  // This rank's running sums as one flat array, for a checkpoint; unpack() restores them into
  // statistics built on the same bins and returns false when the array does not fit.
  std::vector<double> pack() const;
  bool unpack(const std::vector<double>& in);

  // Sums over ranks (collective: every rank calls it with the same number of samples).
  Reduced reduce(const SumAll& sum_all) const;

 private:
  // The two largest of a particle's contact forces.
  struct LargestTwo {
    int contacts = 0;
    double f1 = 0.0, f2 = 0.0;
    Vec3 f1_vec, f2_vec;
    void add(const Vec3& force);
  };
  // One owned particle's contacts during the current sample.
  struct Scratch {
    int contacts = 0;
    LargestTwo forces;  // total contact forces, all contacts (bulk.force_ratio)
    std::array<LargestTwo, kForceVariants> variants;
    Harmonics6 q{};
  };
  void add_particle_contact(std::size_t k, const Vec3& force, double f_n, const Vec3& normal, bool with_base,
                            const Harmonics6& y);

  BinSpec bins_;
  double dt_;
  std::array<double, 2> bulk_;
  BinSums open_;
  std::vector<BinSums> blocks_;
  std::vector<SeriesPoint> series_;  // ke and flux as this rank's sums until reduce()
  std::vector<double> flowing_;      // this rank's flowing particles, per sample
  std::vector<std::size_t> block_ends_;
  const dem::State* state_ = nullptr;
  std::vector<Scratch> scratch_;
  bool scratch_ready_ = false;
  // This sample's sums per bin on this rank, for merge_sample(): M, P (3), W (3), Q, S.
  static constexpr std::size_t kSampleMoments = 9;
  std::vector<double> sample_;
};

}  // namespace bagnold::diagnostics
