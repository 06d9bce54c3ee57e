// SPDX-License-Identifier: MIT
// Oblique impacts with the Coulomb cap: sliding contacts carry |F_t| = mu F_n, sticking ones
// |F_t| < mu F_n; a grazing impact slides, a steep one sticks for part of the contact.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "../support/test_scene.hpp"
#include "bagnold/contact/registry.hpp"
#include "bagnold/dem/engine.hpp"

namespace bagnold {
namespace {

struct CapCheck final : dem::ContactSink {
  double mu;
  int sliding = 0, sticking = 0;
  double worst_sliding = 0, worst_sticking_ratio = 0;
  explicit CapCheck(double m) : mu(m) {}
  void contact(std::size_t, std::size_t, const Vec3&, const contact::PairGeometry&,
               const contact::PairForce& f, bool) override {
    const double ft = norm(f.f_t), cap = mu * std::max(f.f_n, 0.0);
    if (f.sliding) {
      ++sliding;
      worst_sliding = std::max(worst_sliding, std::abs(ft - cap) / cap);
    } else {
      ++sticking;
      worst_sticking_ratio = std::max(worst_sticking_ratio, cap > 0 ? ft / cap : 0.0);
    }
  }
};

CapCheck oblique_impact(double impact_angle_deg, double mu) {
  const auto scene = test::linear_scene(2e5, 0.8, mu);
  dem::State s;
  s.box.lx = s.box.lz = 50.0;
  s.gravity = {};
  const double a = impact_angle_deg * M_PI / 180.0;  // angle between velocity and the normal
  s.particles.add_owned(0, {20, 20, 20});
  s.particles.add_owned(1, {21.001, 20, 20}, {-std::cos(a), std::sin(a), 0});
  dem::Engine engine(scene, s);
  CapCheck check(mu);
  for (int n = 0; n < 2000; ++n) engine.step(&check);
  return check;
}

TEST(Friction, GrazingImpactSlidesAtTheCap) {
  const auto c = oblique_impact(80.0, 0.5);
  EXPECT_GT(c.sliding, 10);
  EXPECT_LT(c.worst_sliding, 1e-12);  // rescaled exactly onto the cap
  EXPECT_LE(c.worst_sticking_ratio, 1.0);
}

TEST(Friction, SteepImpactSticksBelowTheCap) {
  const auto c = oblique_impact(10.0, 0.5);
  EXPECT_GT(c.sticking, 10);
  EXPECT_LE(c.worst_sticking_ratio, 1.0 + 1e-12);
  EXPECT_LT(c.worst_sliding, 1e-12);
}

TEST(Friction, WithoutCapTheSpringIsUnbounded) {
  const auto scene = test::linear_scene(2e5, 0.8, std::nullopt);
  EXPECT_EQ(contact::tangential_kind(scene), contact::Tangential::spring);
  const auto capped = test::linear_scene(2e5, 0.8, 0.5);
  EXPECT_EQ(contact::tangential_kind(capped), contact::Tangential::coulomb);
}

// One contact held at a fixed overlap and dragged at a constant tangential speed v: once the
// spring has reached the cap every step slides, and the Coulomb work per unit time is
// mu F_n v exactly. (The drop in spring energy, the earlier estimate, adds 1/2 k_t (v dt)^2 per
// step: 2.9 % here.) Over the whole drag the work is mu F_n (distance - the cap's spring length).
TEST(Friction, CoulombWorkOfOneSlidingContact) {
  using Law = contact::Law<contact::Linear, contact::Tangential::coulomb>;
  Law law;
  law.normal = {2e5, 0.0};
  law.tangential = {2e5 * 2.0 / 7.0, 0.0, 0.5};
  const double dt = 1e-4, v = 1.0, overlap = 1e-3;
  contact::PairGeometry g{};
  g.n = {0, 1, 0};
  g.distance = kDiameter - overlap;
  g.overlap = overlap;
  g.v_t = {v, 0, 0};
  g.slip = {v * dt, 0, 0};
  const double cap = 0.5 * 2e5 * overlap;
  Vec3 u_t;
  double work = 0.0;
  int sliding = 0;
  const int steps = 400;  // the spring reaches the cap (u = 1.75e-3) in the 18th step
  for (int k = 0; k < steps; ++k) {
    const contact::PairForce f = law.evaluate(g, u_t, dt);
    work += f.power_slip * dt;
    if (f.sliding && sliding++ > 0) {  // the first sliding step slides only part of v dt
      EXPECT_NEAR(f.power_slip, cap * v, 1e-9 * cap * v) << "step " << k;
    }
  }
  EXPECT_GT(sliding, steps - 20);
  const double spring_at_cap = cap / law.tangential.k_t;
  EXPECT_NEAR(work, cap * (steps * v * dt - spring_at_cap), 1e-9 * cap * steps * v * dt);
}

// Without a cap the tangential spring still holds energy when a contact ends, and that energy
// is lost with the history: in an oblique impact, the kinetic energy lost is the normal dashpot's
// work plus what the spring held at separation, which the sink is told (contact_ended). With
// k_t = k_n (not 2/7, which makes the tangential period match the contact time) that is a good
// part of the loss. The balance closes to first order in dt: the contact ends somewhere inside
// its last step, where the spring still changes at the rate F_t.v_t (measured: 0.37 % of the
// loss at 0.001 t_c, 1.5 % at 0.004, 9 % at 0.02).
struct EnergyLedger final : dem::ContactSink {
  double dt, dashpot = 0.0, released = 0.0;
  int ended = 0;
  explicit EnergyLedger(double step) : dt(step) {}
  void contact(std::size_t, std::size_t, const Vec3&, const contact::PairGeometry&, const contact::PairForce& f,
               bool) override {
    dashpot += (f.power_normal + f.power_tangential + f.power_slip) * dt;
  }
  void contact_ended(std::size_t, std::size_t, const Vec3&, double e) override {
    released += e;
    ++ended;
  }
};

double kinetic_energy(const dem::State& s) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.particles.n_owned; ++i)
    e += 0.5 * kMass * norm2(s.particles.velocity[i]) + 0.5 * kInertia * norm2(s.particles.spin[i]);
  return e;
}

// The kinetic energy lost, and the dashpot's work + the spring energy released, in one impact.
std::array<double, 3> oblique_impact_ledger(double dt_factor) {
  auto scene = test::linear_scene(2e5, 0.8, std::nullopt, dt_factor);
  scene.contact.kt_over_kn = 1.0;
  config::resolve(scene);
  dem::State s;
  s.box.lx = s.box.lz = 50.0;
  s.gravity = {};
  const double a = 60.0 * M_PI / 180.0;
  s.particles.add_owned(0, {20, 20, 20});
  s.particles.add_owned(1, {21.0001, 20, 20}, {-std::cos(a), std::sin(a), 0});
  dem::Engine engine(scene, s);
  EnergyLedger ledger(scene.resolved.dt);
  const double before = kinetic_energy(s);
  while (ledger.ended == 0 && s.step < 100000) engine.step(&ledger);
  EXPECT_EQ(ledger.ended, 1);
  return {before - kinetic_energy(s), ledger.dashpot, ledger.released};
}

TEST(Friction, SpringEnergyAtSeparationIsLostAndCounted) {
  const auto [lost, dashpot, released] = oblique_impact_ledger(0.001);
  EXPECT_GT(released, 0.2 * lost);
  EXPECT_NEAR(dashpot + released, lost, 5e-3 * lost);
  const auto coarse = oblique_impact_ledger(0.004);  // first order: 4 times the step, ~4 times the error
  const double error_ratio = (coarse[1] + coarse[2] - coarse[0]) / (dashpot + released - lost);
  EXPECT_GT(error_ratio, 3.0);
  EXPECT_LT(error_ratio, 5.5);
}

}  // namespace
}  // namespace bagnold
