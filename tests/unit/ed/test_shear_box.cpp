// SPDX-License-Identifier: MIT
// Whole shear-box runs against results that do not come from this code: the Carnahan–Starling
// equation of state and Enskog's collision rate at equilibrium, and an independent event-driven code
// and the paper's fit (Eq. 6, Table III) under shear; and an fcc crystal for the Q6 threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>

#include "bagnold/ed/bond_order.hpp"
#include "bagnold/ed/box_state.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/packing.hpp"
#include "bagnold/ed/shear_box.hpp"

using namespace bagnold;
using namespace bagnold::ed;

namespace {

std::map<std::string, MeanErr> bulk(const ShearBoxResult& r) { return {r.bulk.begin(), r.bulk.end()}; }

ShearBoxResult run(double phi, double e_n, double e_t, double shear_rate, double equilibrate, double average,
                   std::uint64_t seed = 2) {
  config::ShearBoxSpec spec;
  spec.count = 500;
  spec.phi = phi;
  spec.e_n = e_n;
  spec.e_t = e_t;
  spec.shear_rate = shear_rate;
  spec.equilibrate_collisions_per_particle = equilibrate;
  spec.collisions_per_particle = average;
  return run_shear_box(spec, seed, {});
}

}  // namespace

// tc_elastic_fraction: absent without the TC model; 1 when tc outlasts the run, for then every
// sphere has collided before any collision of the averaging (the count itself: test_engine.cpp).
TEST(ShearBox, TheTcFractionIsOneWhenTcOutlastsTheRunAndAbsentWithoutIt) {
  config::ShearBoxSpec spec;
  spec.count = 500;
  spec.phi = 0.5;
  spec.equilibrate_collisions_per_particle = 20.0;
  spec.collisions_per_particle = 20.0;
  EXPECT_FALSE(run_shear_box(spec, 3, {}).tc_elastic_fraction.has_value());
  spec.tc_duration = 1e9;
  const ShearBoxResult r = run_shear_box(spec, 3, {});
  ASSERT_TRUE(r.tc_elastic_fraction.has_value()) << r.failure_message;
  EXPECT_EQ(*r.tc_elastic_fraction, 1.0);
}

// Elastic rough spheres at rest (γ̇ = 0): the fluid branch, φ = 0.30 and 0.45.
TEST(ShearBox, ElasticEquilibriumMatchesCarnahanStarlingAndEnskog) {
  for (const double phi : {0.30, 0.45}) {
    const ShearBoxResult r = run(phi, 1.0, 1.0, 0.0, 100.0, 800.0);
    ASSERT_EQ(r.flow_state, "steady") << r.failure_message;
    auto b = bulk(r);
    const double n = 6.0 * phi / std::numbers::pi;
    const double t = b["temperature"].mean;
    const double z = (1.0 + phi + phi * phi - phi * phi * phi) / std::pow(1.0 - phi, 3);  // CS
    const double g0 = (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
    const double enskog = 24.0 * phi * g0 * std::sqrt(t / std::numbers::pi);
    EXPECT_NEAR(b["pressure"].mean / (n * t * z), 1.0, 0.02) << "phi " << phi;
    EXPECT_NEAR(b["collision_rate"].mean / enskog, 1.0, 0.02) << "phi " << phi;
    // Molecular chaos: Gaussian pair velocities, α = (3/2)^(1/2), C = 0 (Eqs. 8, 10 at e_n = 1).
    EXPECT_NEAR(b["alpha"].mean, std::sqrt(1.5), 0.03) << "phi " << phi;
    EXPECT_NEAR(b["C"].mean, 0.0, 0.1) << "phi " << phi;
    EXPECT_NEAR(b["anisotropy_xx"].mean, 1.0, 0.03);
    EXPECT_NEAR(b["anisotropy_rot"].mean, 1.0, 0.03);  // equipartition with rotation
    EXPECT_EQ(b.count("nu_star"), 0u);                  // γ̇-scaled: not defined at rest
    EXPECT_EQ(b.count("mu"), 0u);
    EXPECT_EQ(r.order, "random");
  }
}

// Sheared rough inelastic spheres, e_n = 0.8, e_t = 1, φ = 0.5, N = 500. References: per-particle
// collision rate 78.7 γ̇ from an independent event-driven code (PARAMETERS.md); ν* = 39.1 from
// Eq. 6 with Table III. Tolerance 4%: the error (one σ) of this run is about 1.5%, and N = 500 is
// the paper's size. Energy balance (shear work −σ_xy γ̇ = dissipation D) and Ω_z = −γ̇/2 (Fig. 16)
// hold for any correct steady state. The verdict must not fire: every drift within 3 err < 0.1.
TEST(ShearBox, ShearedRoughSpheresMatchIndependentCodeAndEq6) {
  const ShearBoxResult r = run(0.5, 0.8, 1.0, 1.0, 500.0, 2000.0);
  // One realisation: no drift may be significant, but whether 3 err stays under the tolerance
  // depends on it (the native build reads "steady", the sanitizer build's other rounding of the
  // same run "unknown"), so either of the two verdicts that find no drift passes.
  ASSERT_TRUE(r.flow_state == "steady" || r.flow_state == "unknown") << r.flow_state << " " << r.failure_message;
  ASSERT_EQ(r.drifts.size(), 4u);
  for (const auto& [name, d] : r.drifts) EXPECT_LT(std::abs(d.slope), kSignificance * d.err) << name;
  auto b = bulk(r);
  EXPECT_NEAR(b["collision_rate"].mean / 78.7, 1.0, 0.04);
  EXPECT_NEAR(b["nu_star"].mean / 39.1, 1.0, 0.04);
  EXPECT_NEAR(b["collision_rate"].mean, 2.0 * b["nu_star"].mean, 1e-9);
  const double t_star = b["T_star"].mean;
  EXPECT_NEAR(b["D_star"].mean * std::pow(t_star, 1.5) / -b["B_xy"].mean, 1.0, 0.03);
  EXPECT_NEAR(b["omega_ratio"].mean, -0.5, 0.03);
  EXPECT_NEAR(b["B_xx"].mean / b["B_yy"].mean, 1.0, 0.05);
  EXPECT_LT(b["B_zz"].mean, b["B_yy"].mean);
  // μ = −σ_xy/σ_yy per block: the mean of the blocks' ratios is the ratio of the means to well
  // within its error, and its error is smaller than the one propagated as if B_xy and B_yy were
  // independent (they move together).
  const double mu = -b["B_xy"].mean / b["B_yy"].mean;
  EXPECT_NEAR(b["mu"].mean, mu, 0.2 * b["mu"].err + 1e-4);
  EXPECT_LT(b["mu"].err, mu * std::hypot(b["B_xy"].err / b["B_xy"].mean, b["B_yy"].err / b["B_yy"].mean));
  EXPECT_LT(b["q6"].mean, 0.05);
  EXPECT_EQ(r.order, "random");
  EXPECT_EQ(r.collisions, 1000000u);
  double area = 0.0;
  for (std::size_t k = 0; k < r.wn_histogram.size(); ++k) area += r.wn_histogram[k] * (r.wn_edges[k + 1] - r.wn_edges[k]);
  EXPECT_NEAR(area, 1.0, 1e-9);
}

// The verdict must fire: production straight from the hot start (T = 4 γ̇² d², no equilibration)
// while the box cools towards T* ≈ 0.7 in its first few collisions per particle.
TEST(ShearBox, ProductionFromTheHotStartIsDrifting) {
  const ShearBoxResult r = run(0.5, 0.8, 1.0, 1.0, 0.0, 40.0);
  EXPECT_EQ(r.flow_state, "drifting");
  std::map<std::string, Drift> d(r.drifts.begin(), r.drifts.end());
  EXPECT_LT(d["temperature"].slope, -kSignificance * d["temperature"].err);
}

// φ = 0.60 is beyond arrested dynamics for e_n = 0.8 (φ_ad = 0.585, Table III): the sheared box
// collapses. It must be named as such, with what to change, in one line, and soon: the run stops
// at the first window of 10^4 collisions whose clock is below 10^-3 of the reference
// (test_box_state.cpp and ClockWatchNamesTheCollapseSoonAfterTheClockStops below).
TEST(ShearBox, ADenseInelasticBoxCollapsesAndSaysWhatToChange) {
  const ShearBoxResult r = run(0.60, 0.8, 1.0, 1.0, 20000.0, 20000.0);
  ASSERT_EQ(r.flow_state, "inelastic_collapse");
  for (const char* word : {"inelastic collapse", "shear_box.phi = 0.6", "shear_box.e_n = 0.8", "shear_box.tc_duration"})
    EXPECT_NE(r.failure_message.find(word), std::string::npos) << word << " in: " << r.failure_message;
  EXPECT_EQ(r.failure_message.find('\n'), std::string::npos);
  EXPECT_TRUE(r.bulk.empty());
  EXPECT_LT(r.wall_s, 30.0);
}

// The densest steady states of the paper (φ = 0.56, e_n = 0.6) raise the collision rate tenfold
// over the hot start's, far from a stall: the watch must not fire.
TEST(ShearBox, TheDensestPaperStateIsNoCollapse) {
  const ShearBoxResult r = run(0.56, 0.6, 1.0, 1.0, 1000.0, 1000.0);
  EXPECT_NE(r.flow_state, "inelastic_collapse") << r.failure_message;
  EXPECT_NE(r.flow_state, "overlap") << r.failure_message;
}

namespace {

// The times of the last collisions, for a look back from the end of a run.
struct CollisionTimes : CollisionObserver {
  explicit CollisionTimes(std::size_t keep) : times(keep) {}
  void on_collision(const CollisionRecord& r) override { times[count++ % times.size()] = r.time; }
  double at(std::uint64_t c) const { return times[(c - 1) % times.size()]; }  // of collision c, from 1
  std::vector<double> times;
  std::uint64_t count = 0;
};

}  // namespace

// The box above driven by hand from the same kind of start (hot, T = 4), the watch at its settings
// (windows of 10^4 collisions, stall below 10^-3 of the first) against a look back over the last
// 2×10^5 collisions: the clock was last seen running at collision c_s, the last whose 1000
// predecessors took at least 10^-3 of the reference time each on average. The collapse must be
// named (by the watch, or by the engine's own test of bursts) within 10^5 collisions of c_s; the
// whole-run average it was compared with before named it only after ~10^7 (issue 18).
TEST(ShearBox, ClockWatchNamesTheCollapseSoonAfterTheClockStops) {
  constexpr std::size_t n = 500;
  const Packing packing = random_packing(n, 0.60, 2);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> v(n), w(n);
  Vec3 mean;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = 2.0 * Vec3{g(rng), g(rng), g(rng)};
    w[i] = std::sqrt(4.0 / kInertia) * Vec3{g(rng), g(rng), g(rng)} - Vec3{0.0, 0.0, 0.5};
    mean += (1.0 / n) * v[i];
  }
  for (std::size_t i = 0; i < n; ++i) v[i] += Vec3{packing.positions[i].y - 0.5 * packing.length, 0.0, 0.0} - mean;
  EngineParams params;
  params.length = packing.length;
  params.e_n = 0.8;
  params.e_t = 1.0;
  params.shear_rate = 1.0;
  Engine engine(params, packing.positions, v, w);
  ClockWatch watch(0, 0.0);
  CollisionTimes times(200000);
  bool named = false;
  while (!named && engine.collisions() < 50000000u) {
    const RunStatus status = engine.run(watch.next_check(), std::numeric_limits<double>::infinity(), &times);
    ASSERT_NE(status, RunStatus::overlap) << engine.failure_message();
    named = status == RunStatus::inelastic_collapse || watch.stalled(engine.collisions(), engine.time());
  }
  ASSERT_TRUE(named);
  const std::uint64_t end = engine.collisions();
  ASSERT_GT(end, 200000u);
  const double running = watch.fraction() * watch.reference();
  std::uint64_t last_running = 0;
  for (std::uint64_t c = end; c > end - 200000 + 1000 && last_running == 0; --c)
    if (times.at(c) - times.at(c - 1000) >= 1000.0 * running) last_running = c;
  ASSERT_GT(last_running, 0u) << "stalled for 2e5 collisions before it was named";
  EXPECT_LE(end - last_running, 100000u);
}

TEST(ShearBox, PerfectlyPlasticCollisionsCollapseAndStopTheRun) {
  const ShearBoxResult r = run(0.3, 0.0, -1.0, 1.0, 200.0, 200.0);
  EXPECT_EQ(r.flow_state, "inelastic_collapse");
  EXPECT_FALSE(r.failure_message.empty());
  EXPECT_TRUE(r.bulk.empty());
}

TEST(ShearBox, BadSpecsNameTheirKey) {
  config::ShearBoxSpec spec;
  spec.shear_rate = 0.0;  // with e_n = 0.8: no steady state at rest
  EXPECT_THROW(run_shear_box(spec, 1, {}), std::invalid_argument);
  spec = {};
  spec.phi = 0.7;
  try {
    run_shear_box(spec, 1, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shear_box.phi"), std::string::npos);
  }
}

namespace {

struct BondRecorder : CollisionObserver {
  BondOrder bonds;
  void on_collision(const CollisionRecord& r) override { bonds.add((1.0 / norm(r.separation)) * r.separation); }
};

}  // namespace

// Calibration of kOrderedQ6 on an ordered state of this code: an fcc crystal of 864 spheres at
// φ = 0.60 (above melting, 0.545), elastic and smooth at rest, gives Q6 ≈ 0.53 over its collision
// normals (thermal motion spreads fcc's twelve bonds, 0.575). Q6 is the norm of the mean harmonics,
// so crystal bonds diluted by isotropic ones give Q6 in proportion to the crystal's share: the
// threshold 0.15 calls a state ordered once about 28% of its collisions are crystal-like, well above
// the random states (≤ 0.07, shear_box.hpp).
TEST(ShearBox, AnFccCrystalCalibratesTheOrderedThreshold) {
  const Packing lattice = fcc_lattice(864, 0.6);  // 6³ cubic cells
  const std::vector<Vec3>& r = lattice.positions;
  const std::size_t n = r.size();
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> v(n);
  for (Vec3& u : v) u = {g(rng), g(rng), g(rng)};
  EngineParams params;
  params.length = lattice.length;
  Engine engine(params, r, v, std::vector<Vec3>(n));
  constexpr double forever = std::numeric_limits<double>::infinity();
  ASSERT_EQ(engine.run(20 * n, forever), RunStatus::ok);
  BondRecorder crystal;
  ASSERT_EQ(engine.run(engine.collisions() + 50 * n, forever, &crystal), RunStatus::ok);
  const double q6 = crystal.bonds.q6();
  EXPECT_GT(q6, 0.5);
  EXPECT_LT(q6, 0.575);

  const double share = kOrderedQ6 / q6;
  EXPECT_NEAR(share, 0.28, 0.02);
  BondOrder diluted = crystal.bonds;
  const auto isotropic = static_cast<std::uint64_t>(static_cast<double>(crystal.bonds.bonds()) * (1.0 / share - 1.0));
  for (std::uint64_t k = 0; k < isotropic; ++k) {
    const Vec3 u{g(rng), g(rng), g(rng)};
    diluted.add((1.0 / norm(u)) * u);
  }
  EXPECT_NEAR(diluted.q6(), kOrderedQ6, 0.01);
}

// The lattice start (shear_box.start = "fcc"): 4 n³ spheres at exactly the scene's φ, no two closer
// than the fcc neighbour distance a/√2 = (π/(3√2 φ))^(1/3) d; any other count is refused naming the
// nearest that work.
TEST(ShearBox, TheFccStartIsALatticeAtPhiOfFourNCubedSpheres) {
  EXPECT_EQ(fcc_cells(500), 5u);
  EXPECT_EQ(fcc_cells(864), 6u);
  EXPECT_EQ(fcc_cells(400), 0u);
  const Packing p = fcc_lattice(500, 0.58);
  ASSERT_EQ(p.positions.size(), 500u);
  EXPECT_NEAR(500 * std::numbers::pi / 6.0 / std::pow(p.length, 3), 0.58, 1e-12);
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.positions.size(); ++i)
    for (std::size_t j = i + 1; j < p.positions.size(); ++j) {
      Vec3 d = p.positions[i] - p.positions[j];
      for (double* x : {&d.x, &d.y, &d.z}) *x -= p.length * std::nearbyint(*x / p.length);
      closest = std::min(closest, norm(d));
    }
  EXPECT_NEAR(closest, std::cbrt(std::numbers::pi / (3.0 * std::sqrt(2.0) * 0.58)), 1e-12);

  config::ShearBoxSpec spec;
  spec.start = config::ShearBoxStart::fcc;
  spec.count = 400;
  try {
    run_shear_box(spec, 1, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shear_box.count"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("256 or 500"), std::string::npos) << e.what();
  }
}

// An fcc crystal of elastic spheres at rest above melting (φ = 0.60) stays a crystal from the
// lattice start: the run reports it ordered (Q6 of its collisions about 0.53, shear_box.hpp).
TEST(ShearBox, AnElasticCrystalStartedOnTheLatticeStaysOrdered) {
  config::ShearBoxSpec spec;
  spec.start = config::ShearBoxStart::fcc;
  spec.count = 500;
  spec.phi = 0.60;
  spec.e_n = 1.0;
  spec.e_t = -1.0;
  spec.shear_rate = 0.0;
  spec.equilibrate_collisions_per_particle = 20.0;
  spec.collisions_per_particle = 100.0;
  const ShearBoxResult r = run_shear_box(spec, 1, {});
  ASSERT_NE(r.flow_state, "overlap") << r.failure_message;
  EXPECT_EQ(r.order, "ordered");
  EXPECT_GT(bulk(r)["q6"].mean, 0.45);
}
