// SPDX-License-Identifier: MIT
// The temperature of Eq. 5 is measured about the exact streaming profile of Lees–Edwards shear,
// u_x = γ̇ (y − L/2), at each particle's own height: not about a binned mean, which would take up
// part of the fluctuations (10 bins of 50 particles remove about 2% of T), nor about a stale height.
#include <gtest/gtest.h>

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
