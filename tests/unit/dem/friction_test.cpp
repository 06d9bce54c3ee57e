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

}  // namespace
}  // namespace bagnold
