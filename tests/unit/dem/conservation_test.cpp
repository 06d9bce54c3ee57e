// SPDX-License-Identifier: MIT
// Many-particle checks of the integrator: energy error of an elastic run scales as dt^2,
// momentum is exact without gravity, frozen particles never move, and the contact history
// does not depend on when the Verlet list happens to be rebuilt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../support/test_scene.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/setup/chute.hpp"

namespace bagnold {
namespace {

// A loose random gas of n spheres in a periodic 6 d x 6 d column with random velocities.
dem::State random_gas(std::size_t n, double speed, std::uint64_t seed) {
  dem::State s;
  s.box.lx = s.box.lz = 6.0;
  setup::insert_random(s, n, 0.3, seed);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> gauss(0.0, speed);
  for (auto& v : s.particles.velocity) v = {gauss(rng), gauss(rng), gauss(rng)};
  for (auto& w : s.particles.spin) w = {gauss(rng), gauss(rng), gauss(rng)};
  return s;
}

// Kinetic + gravitational + floor + normal spring energy (elastic, normal-only law).
double total_energy(const dem::State& s, double k_n) {
  const Particles& p = s.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    e += 0.5 * kMass * norm2(p.velocity[i]) - kMass * dot(s.gravity, p.position[i]);
    const double floor_overlap = 0.5 - p.position[i].y;
    if (floor_overlap > 0) e += 0.5 * k_n * floor_overlap * floor_overlap;
  }
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (p.id[j] <= p.id[i]) continue;
      Vec3 r = p.position[i] - p.position[j];
      r.x -= s.box.lx * std::round(r.x / s.box.lx);
      r.z -= s.box.lz * std::round(r.z / s.box.lz);
      const double overlap = 1.0 - norm(r);
      if (overlap > 0 && j < p.n_owned) e += 0.5 * k_n * overlap * overlap;
    }
  }
  return e;
}

double max_energy_error(double dt_factor) {
  auto scene = test::linear_scene(2e5, 1.0, std::nullopt, dt_factor);
  scene.contact.kt_over_kn = 0.0;
  config::resolve(scene);
  dem::State s = random_gas(150, 1.0, 7);
  dem::Engine engine(scene, s);
  engine.set_floor(0.0);
  const double e0 = total_energy(s, scene.contact.k_n);
  double worst = 0.0;
  const double duration = 2.0;
  const auto steps = static_cast<int>(duration / engine.dt());
  for (int n = 0; n < steps; ++n) {
    engine.step();
    if (n % 20 == 0) worst = std::max(worst, std::abs(total_energy(s, scene.contact.k_n) - e0));
  }
  return worst;
}

TEST(Conservation, ElasticEnergyErrorScalesAsDtSquared) {
  const double coarse = max_energy_error(0.04), fine = max_energy_error(0.02);
  // Velocity Verlet is second order: halving dt divides the energy error by about 4.
  EXPECT_GT(coarse / fine, 3.0);
  EXPECT_LT(coarse / fine, 5.5);
}

TEST(Conservation, MomentumIsExactWithoutGravity) {
  const auto scene = test::linear_scene(2e5, 0.7, 0.5);
  dem::State s = random_gas(200, 2.0, 11);
  s.gravity = {};
  auto momentum = [&] {
    Vec3 m{};
    for (std::size_t i = 0; i < s.particles.n_owned; ++i) m += s.particles.velocity[i];
    return m;
  };
  const Vec3 p0 = momentum();
  dem::Engine engine(scene, s);
  for (int n = 0; n < 5000; ++n) engine.step();
  const Vec3 p1 = momentum();
  EXPECT_GT(engine.counters().new_contacts, 100u);  // the gas did collide
  EXPECT_NEAR(p1.x, p0.x, 1e-11);
  EXPECT_NEAR(p1.y, p0.y, 1e-11);
  EXPECT_NEAR(p1.z, p0.z, 1e-11);
}

TEST(Conservation, FrozenParticlesNeverMove) {
  auto scene = test::linear_scene(2e5, 0.8, 0.5);
  scene.particles.count = 150;
  scene.box.base_x = scene.box.base_z = 5.0;
  dem::State s = setup::pour_chute(scene, [](const std::string&) {});
  std::vector<std::pair<std::uint64_t, Vec3>> base;
  for (std::size_t i = 0; i < s.particles.n_owned; ++i)
    if (s.particles.frozen[i]) base.emplace_back(s.particles.id[i], s.particles.position[i]);
  ASSERT_EQ(base.size(), 50u);  // 2 layers x 25 d^2 x 1 per d^2
  dem::Engine engine(scene, s);
  for (int n = 0; n < 3000; ++n) engine.step();
  for (const auto& [id, r] : base) {
    const auto i = static_cast<std::size_t>(
        std::find(s.particles.id.begin(), s.particles.id.begin() + s.particles.n_owned, id) -
        s.particles.id.begin());
    Vec3 wrapped = r;
    s.box.wrap(wrapped);
    EXPECT_EQ(s.particles.position[i].x, wrapped.x);
    EXPECT_EQ(s.particles.position[i].y, wrapped.y);
    EXPECT_EQ(s.particles.position[i].z, wrapped.z);
    EXPECT_EQ(norm2(s.particles.velocity[i]), 0.0);
  }
}

// The same frictional pile run with a tiny skin (a rebuild almost every step) and a large one
// (few rebuilds): if history were lost or mixed up at a rebuild, the runs would part at once.
TEST(Conservation, HistorySurvivesRebuilds) {
  auto run = [](double skin) {
    auto scene = test::linear_scene(2e5, 0.8, 0.5);
    scene.neighbor.skin = skin;
    dem::State s = random_gas(120, 0.5, 5);
    dem::Engine engine(scene, s);
    engine.set_floor(0.0);
    for (int n = 0; n < 3000; ++n) engine.step();
    std::vector<Vec3> by_id(s.particles.n_owned);
    for (std::size_t i = 0; i < s.particles.n_owned; ++i) by_id[s.particles.id[i]] = s.particles.position[i];
    return std::pair{by_id, engine.rebuilds()};
  };
  const auto [small, small_rebuilds] = run(0.02);
  const auto [large, large_rebuilds] = run(0.5);
  EXPECT_GT(small_rebuilds, 5 * large_rebuilds);
  double worst = 0.0;
  for (std::size_t i = 0; i < small.size(); ++i) {
    Vec3 d = small[i] - large[i];
    d.x -= 6.0 * std::round(d.x / 6.0);
    d.z -= 6.0 * std::round(d.z / 6.0);
    worst = std::max(worst, norm(d));
  }
  EXPECT_LT(worst, 1e-9);  // round-off from a different summation order only (seen: 1e-13)
}

}  // namespace
}  // namespace bagnold
