// SPDX-License-Identifier: MIT
// The temperature of Eq. 5 is measured about the exact streaming profile of Lees–Edwards shear,
// u_x = γ̇ (y − L/2), at each particle's own height: not about a binned mean, which would take up
// part of the fluctuations (10 bins of 50 particles remove about 2% of T), nor about a stale height.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "bagnold/core/particles.hpp"
#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/measurements.hpp"
#include "bagnold/ed/packing.hpp"

using namespace bagnold;
using namespace bagnold::ed;

namespace {

struct SlidingFaceCrossings : CollisionObserver {
  void on_collision(const CollisionRecord&) override { ++collisions; }
  void on_boundary_crossing(const BoundaryCrossing&) override { ++crossings; }
  int collisions = 0, crossings = 0;
};

double value(const std::vector<std::pair<std::string, double>>& values, const std::string& name) {
  for (const auto& [key, v] : values)
    if (key == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

// 500 spheres on a dilute fcc lattice (φ = 0.05, neighbours 2.5 d apart) under γ̇ = 1, whose
// streaming speeds reach ±8.7 √(T/m) with T = 10^-4 of fluctuations: free flights only (no
// collisions for t = 5), during which each u'_x changes as du'_x/dt = −γ̇ u_y (homogeneous shear),
// the top layer leaves through the sliding face y = L and the image windows move on at every
// window event. T (translational, m⟨u'²⟩/3) and T of Eq. 5 (with I⟨(ω − Ω)²⟩) must be those of the
// fluctuations drawn, moved on by that rule, to 1e-9.
TEST(Measurements, TemperatureIsAboutTheExactStreamingProfile) {
  constexpr std::size_t n = 500;
  constexpr double gamma = 1.0, temperature = 1e-4, duration = 5.0;
  Packing lattice = fcc_lattice(n, 0.05);
  const double length = lattice.length;
  const double lift = length / 20.0 - 0.02;  // the top layer (a/4 below y = L) starts 0.02 below it
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> u(n), positions(n), velocities(n), spins(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = std::sqrt(temperature / kMass) * Vec3{g(rng), g(rng), g(rng)};
    spins[i] = std::sqrt(temperature / kInertia) * Vec3{g(rng), g(rng), g(rng)} - Vec3{0.0, 0.0, 0.5 * gamma};
    positions[i] = lattice.positions[i] + Vec3{0.0, lift, 0.0};
    velocities[i] = u[i] + Vec3{gamma * (positions[i].y - 0.5 * length), 0.0, 0.0};
  }
  // Expected, at t = duration: u'_x = u'_x(0) − γ̇ u_y t; spins unchanged.
  double uu = 0.0, ww = 0.0;
  Vec3 omega;
  for (std::size_t i = 0; i < n; ++i) omega += (1.0 / n) * spins[i];
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 later{u[i].x - gamma * u[i].y * duration, u[i].y, u[i].z};
    uu += kMass * norm2(later) / n;
    ww += kInertia * norm2(spins[i] - omega) / n;
  }

  EngineParams params;
  params.length = length;
  params.shear_rate = gamma;
  Engine engine(params, positions, velocities, spins);
  SlidingFaceCrossings events;
  ASSERT_EQ(engine.run(1000, duration, &events), RunStatus::ok);
  ASSERT_EQ(engine.time(), duration);
  ASSERT_EQ(events.collisions, 0);
  EXPECT_GT(events.crossings, 10);
  EXPECT_GT(engine.stats().window_events, 10u);

  ShearBoxRecorder recorder(1.0);
  recorder.begin_block(duration);
  recorder.sample(engine);
  recorder.end_block(duration + 1.0);
  const auto values = block_values(recorder.blocks().back(), {n, length, gamma});
  EXPECT_NEAR(value(values, "temperature") / (uu / 3.0), 1.0, 1e-9);
  EXPECT_NEAR(block_temperature(recorder.blocks().back()) / ((uu + ww) / 6.0), 1.0, 1e-9);  // Eq. 5
  EXPECT_NEAR(value(values, "T_star") * gamma * gamma / ((uu + ww) / 6.0), 1.0, 1e-9);
}

namespace {

// A sheared box on the fcc lattice (4000 spheres, φ = 0.3) whose fluctuations are drawn at
// T = 10^-2 about the streaming profile, each layer of own_mean_layers() given, on request, a
// motion of its own: U_x, U_z and a spin offset, of the size of the fluctuations.
Block layered_sample(bool layer_motion) {
  constexpr std::size_t n = 4000;
  constexpr double gamma = 1.0, temperature = 1e-2;
  const Packing lattice = fcc_lattice(n, 0.3);
  const double length = lattice.length;
  const std::size_t layers = own_mean_layers(length);
  std::mt19937_64 rng(5), offsets(6);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> u_layer(layers), w_layer(layers);
  for (std::size_t l = 0; l < layers; ++l) {
    u_layer[l] = std::sqrt(temperature) * Vec3{g(offsets), 0.0, g(offsets)};
    w_layer[l] = std::sqrt(temperature / kInertia) * Vec3{0.0, 0.0, g(offsets)};
  }
  std::vector<Vec3> velocities(n), spins(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double y = lattice.positions[i].y;
    const auto l = std::min(layers - 1, static_cast<std::size_t>(y / length * static_cast<double>(layers)));
    velocities[i] = std::sqrt(temperature / kMass) * Vec3{g(rng), g(rng), g(rng)} +
                    Vec3{gamma * (y - 0.5 * length), 0.0, 0.0} + (layer_motion ? u_layer[l] : Vec3{});
    spins[i] = std::sqrt(temperature / kInertia) * Vec3{g(rng), g(rng), g(rng)} + (layer_motion ? w_layer[l] : Vec3{});
  }
  EngineParams params;
  params.length = length;
  params.shear_rate = gamma;
  const Engine engine(params, lattice.positions, velocities, spins);
  ShearBoxRecorder recorder(1.0);
  recorder.begin_block(0.0);
  recorder.sample(engine);
  recorder.end_block(1.0);
  return recorder.blocks().back();
}

}  // namespace

// T_own (the chute's T_star_own, in the box) leaves out each layer's motion as a whole, exactly,
// and without such motion it is T: each layer's mean takes one degree of freedom, so thermal
// motion gives the same temperature (measured 0.09 % apart on this sample; 1 % allowed), where
// Eq. 5's T counts the layers' motion (here +57 %).
TEST(Measurements, TheOwnMeanTemperatureLeavesOutEachLayersMotion) {
  const Block calm = layered_sample(false), moving = layered_sample(true);
  EXPECT_NEAR(block_temperature_own(moving) / block_temperature_own(calm), 1.0, 1e-9);
  EXPECT_NEAR(block_temperature_own(calm) / block_temperature(calm), 1.0, 0.01);
  EXPECT_GT(block_temperature(moving) / block_temperature(calm), 1.3);
}
