// SPDX-License-Identifier: MIT
// The pair loop against stored numbers: 1000 steps of a hot frictional gas falling on a
// floor in a periodic column (contacts forming, sliding, ending, across periodic images and list
// rebuilds), sampled every 10 steps, for each tangential part of both elasticities. The references
// were printed by this test at commit c4eeec2 (the one-pass pair loop), Release -O3 -march=native.
// A rewrite of the loop that keeps the physics reproduces them to round-off, grown by the
// chaotic collisions over 1000 steps: relative 1e-9.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../support/test_scene.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/setup/chute.hpp"

namespace bagnold {
namespace {

struct Sums final : dem::ContactSink {
  double f_n = 0, f_t = 0, v_n = 0;
  std::uint64_t contacts = 0, sliding = 0, new_contacts = 0;
  void contact(std::size_t, std::size_t, const Vec3&, const contact::PairGeometry& g,
               const contact::PairForce& f, bool is_new) override {
    f_n += f.f_n;
    f_t += norm(f.f_t);
    v_n += g.v_n;
    ++contacts;
    sliding += f.sliding;
    new_contacts += is_new;
  }
};

struct Outcome {
  double position, velocity, spin;  // sums of id-weighted components
  Sums sampled;
  std::uint64_t new_contacts, rebuilds;
  double max_overlap;
};

Outcome run(config::Scene scene) {
  scene.neighbor.skin = 0.1;
  dem::State s;
  s.box.lx = s.box.lz = 6.0;
  setup::insert_random(s, 300, 0.3, 3);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> gauss(0.0, 2.0);
  for (auto& v : s.particles.velocity) v = {gauss(rng), gauss(rng), gauss(rng)};
  for (auto& w : s.particles.spin) w = {gauss(rng), gauss(rng), gauss(rng)};
  s.gravity = {std::sin(0.4), -std::cos(0.4), 0.0};
  dem::Engine engine(scene, s);
  engine.set_floor(0.0);
  Outcome out{};
  for (int n = 0; n < 1000; ++n) engine.step(n % 10 == 0 ? &out.sampled : nullptr);
  const Particles& p = s.particles;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Vec3 w{1.0, 2.0, 3.0};
    const double id = static_cast<double>(p.id[i] + 1);
    out.position += id * dot(w, p.position[i]);
    out.velocity += id * dot(w, p.velocity[i]);
    out.spin += id * dot(w, p.spin[i]);
  }
  out.new_contacts = engine.counters().new_contacts;
  out.max_overlap = engine.counters().max_overlap;
  out.rebuilds = engine.rebuilds();
  return out;
}

struct Reference {
  double position, velocity, spin, f_n, f_t, v_n, max_overlap;
  std::uint64_t contacts, sliding, sampled_new, new_contacts, rebuilds;
};

void expect_matches(const Outcome& o, const Reference& r) {
  constexpr double tol = 1e-9;
  auto near = [](double a, double b) { return std::abs(a - b) <= tol * std::abs(b); };
  EXPECT_PRED2(near, o.position, r.position);
  EXPECT_PRED2(near, o.velocity, r.velocity);
  EXPECT_PRED2(near, o.spin, r.spin);
  EXPECT_PRED2(near, o.sampled.f_n, r.f_n);
  EXPECT_PRED2(near, o.sampled.f_t, r.f_t);
  EXPECT_PRED2(near, o.sampled.v_n, r.v_n);
  EXPECT_PRED2(near, o.max_overlap, r.max_overlap);
  EXPECT_EQ(o.sampled.contacts, r.contacts);
  EXPECT_EQ(o.sampled.sliding, r.sliding);
  EXPECT_EQ(o.sampled.new_contacts, r.sampled_new);
  EXPECT_EQ(o.new_contacts, r.new_contacts);
  EXPECT_EQ(o.rebuilds, r.rebuilds);
}

config::Scene frictionless(config::Scene scene) {
  scene.contact.kt_over_kn = 0.0;
  config::resolve(scene);
  return scene;
}

TEST(Trajectory, LinearCoulomb) {
  expect_matches(run(test::linear_scene(2e5, 0.8, 0.5)),
                 {1244560.3626404409, 12764.949867786358, -5399.103120388093, 676982.93197494745, 216888.6850048335,
                  -46.137037742049408, 0.011452532309654262, 1238, 591, 22, 248, 15});
}

TEST(Trajectory, LinearSpring) {
  expect_matches(run(test::linear_scene(2e5, 0.8, std::nullopt)),
                 {1244429.0393671365, 11947.756464723909, -27912.177255371105, 681961.62401029177, 313846.67263531114,
                  -37.603912999427216, 0.011452532309654262, 1238, 0, 21, 250, 15});
}

TEST(Trajectory, LinearNormalOnly) {
  expect_matches(run(frictionless(test::linear_scene(2e5, 0.8, std::nullopt))),
                 {1246628.6896966023, 18086.709839289353, -660.90952663886935, 753367.67856435105, 0,
                  -33.579239639165309, 0.011608611115471068, 1253, 0, 23, 252, 15});
}

TEST(Trajectory, HertzCoulomb) {
  expect_matches(run(test::hertz_scene(2e5, 50.0, 0.5)),
                 {1244571.9260291965, 13816.632743343325, -20719.398364064618, 732365.52429210616, 226635.19003289082,
                  -287.88938418456843, 0.032901542585762611, 3605, 1599, 24, 244, 15});
}

TEST(Trajectory, HertzNormalOnly) {
  expect_matches(run(frictionless(test::hertz_scene(2e5, 50.0, std::nullopt))),
                 {1245233.0809152839, 21678.051589750379, -660.90952663886708, 788473.33852308081, 0,
                  -339.12750870863096, 0.032896883788332998, 3497, 0, 27, 250, 15});
}

}  // namespace
}  // namespace bagnold
