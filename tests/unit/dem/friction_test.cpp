// SPDX-License-Identifier: MIT
// Oblique impacts with the Coulomb cap: sliding contacts carry |F_t| = mu F_n, sticking ones
// |F_t| < mu F_n; a grazing impact slides, a steep one sticks for part of the contact.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace bagnold
