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
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/shear_box.hpp"

using namespace bagnold;
using namespace bagnold::ed;

namespace {

std::map<std::string, MeanErr> bulk(const ShearBoxResult& r) { return {r.bulk.begin(), r.bulk.end()}; }

ShearBoxResult run(double phi, double e_n, double e_t, double shear_rate, double equilibrate, double average) {
  config::ShearBoxSpec spec;
  spec.count = 500;
  spec.phi = phi;
  spec.e_n = e_n;
  spec.e_t = e_t;
  spec.shear_rate = shear_rate;
  spec.equilibrate_collisions_per_particle = equilibrate;
  spec.collisions_per_particle = average;
  return run_shear_box(spec, 2, {});
}

}  // namespace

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
    EXPECT_EQ(r.order, "random");
  }
}

// Sheared rough inelastic spheres, e_n = 0.8, e_t = 1, φ = 0.5, N = 500. References: per-particle
// collision rate 78.7 γ̇ from an independent event-driven code (PARAMETERS.md); ν* = 39.1 from
// Eq. 6 with Table III. Tolerance 4%: the 2σ error of this run is about 3%, and N = 500 is the
// paper's size. Energy balance (shear work −σ_xy γ̇ = dissipation D) and Ω_z = −γ̇/2 (Fig. 16) hold
// for any correct steady state.
TEST(ShearBox, ShearedRoughSpheresMatchIndependentCodeAndEq6) {
  const ShearBoxResult r = run(0.5, 0.8, 1.0, 1.0, 500.0, 2000.0);
  ASSERT_EQ(r.flow_state, "steady") << r.failure_message;
  auto b = bulk(r);
  EXPECT_NEAR(b["collision_rate"].mean / 78.7, 1.0, 0.04);
  EXPECT_NEAR(b["nu_star"].mean / 39.1, 1.0, 0.04);
  EXPECT_NEAR(b["collision_rate"].mean, 2.0 * b["nu_star"].mean, 1e-9);
  const double t_star = b["T_star"].mean;
  EXPECT_NEAR(b["D_star"].mean * std::pow(t_star, 1.5) / -b["B_xy"].mean, 1.0, 0.03);
  EXPECT_NEAR(b["omega_ratio"].mean, -0.5, 0.03);
  EXPECT_NEAR(b["B_xx"].mean / b["B_yy"].mean, 1.0, 0.05);
  EXPECT_LT(b["B_zz"].mean, b["B_yy"].mean);
  EXPECT_LT(b["q6"].mean, 0.05);
  EXPECT_EQ(r.order, "random");
  EXPECT_EQ(r.collisions, 1000000u);
  double area = 0.0;
  for (std::size_t k = 0; k < r.wn_histogram.size(); ++k) area += r.wn_histogram[k] * (r.wn_edges[k + 1] - r.wn_edges[k]);
  EXPECT_NEAR(area, 1.0, 1e-9);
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
  constexpr int cells = 6;
  const double a = std::cbrt(4.0 * std::numbers::pi / 6.0 / 0.6);  // four spheres per cubic cell
  std::vector<Vec3> r;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const Vec3 b : {Vec3{0, 0, 0}, Vec3{0.5, 0.5, 0}, Vec3{0.5, 0, 0.5}, Vec3{0, 0.5, 0.5}})
          r.push_back(a * Vec3{i + b.x + 0.25, j + b.y + 0.25, k + b.z + 0.25});
  const std::size_t n = r.size();
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> v(n);
  for (Vec3& u : v) u = {g(rng), g(rng), g(rng)};
  EngineParams params;
  params.length = cells * a;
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
