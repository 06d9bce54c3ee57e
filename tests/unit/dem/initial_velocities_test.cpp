// SPDX-License-Identifier: MIT
// chute.initial_temperature (Sec. II: the chute starts "with random initial velocities"): the
// flowing particles get exactly the temperature asked for with no net momentum, the base stays
// at rest, and the packing a seed pours is the same with and without the velocities.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/test_scene.hpp"
#include "bagnold/setup/chute.hpp"

namespace bagnold {
namespace {

config::Scene small_chute(double temperature) {
  config::Scene scene = test::linear_scene(2e5, 0.8, std::nullopt);
  scene.particles.count = 120;
  scene.box.base_x = scene.box.base_z = 4.0;
  scene.chute.initial_temperature = temperature;
  return scene;
}

struct Moments {
  Vec3 mean{};
  Vec3 mean_square{};
  std::size_t flowing = 0;
  double frozen_speed2 = 0.0;
};

Moments moments(const Particles& p) {
  Moments m;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Vec3& v = p.velocity[i];
    if (p.frozen[i]) {
      m.frozen_speed2 += norm2(v);
      continue;
    }
    m.mean += v;
    m.mean_square += Vec3{v.x * v.x, v.y * v.y, v.z * v.z};
    ++m.flowing;
  }
  m.mean *= 1.0 / static_cast<double>(m.flowing);
  m.mean_square *= 1.0 / static_cast<double>(m.flowing);
  return m;
}

TEST(InitialVelocities, HaveTheTemperatureAskedForAndNoNetMomentum) {
  const double temperature = 2.5;
  const dem::State s = setup::pour_chute(small_chute(temperature), [](const std::string&) {});
  const Moments m = moments(s.particles);
  ASSERT_EQ(m.flowing, 120u);
  EXPECT_NEAR(norm(m.mean), 0.0, 1e-12);
  // Exact by construction: the mean over the three components is T to round-off.
  EXPECT_NEAR((m.mean_square.x + m.mean_square.y + m.mean_square.z) / 3.0, temperature, 1e-12);
  // Isotropic within the sampling error of 120 particles: sqrt(2/120) = 13 % per component.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.mean_square[k], temperature, 0.4 * temperature) << "component " << k;
  EXPECT_EQ(m.frozen_speed2, 0.0);
}

TEST(InitialVelocities, LeaveThePackingOfTheSeedAsItIs) {
  const dem::State at_rest = setup::pour_chute(small_chute(0.0), [](const std::string&) {});
  const dem::State moving = setup::pour_chute(small_chute(1.0), [](const std::string&) {});
  ASSERT_EQ(at_rest.particles.n_owned, moving.particles.n_owned);
  for (std::size_t i = 0; i < at_rest.particles.n_owned; ++i) {
    EXPECT_EQ(norm(at_rest.particles.position[i] - moving.particles.position[i]), 0.0) << "particle " << i;
    EXPECT_EQ(at_rest.particles.frozen[i], moving.particles.frozen[i]);
  }
  EXPECT_LT(moments(at_rest.particles).mean_square.x, 1e-4);  // settled: kinetic energy below 1e-5 m g d
  EXPECT_GT(moments(moving.particles).mean_square.x, 0.5);
}

TEST(InitialVelocities, AreDeterministicForASeedAndDifferBetweenSeeds) {
  const Particles packing = setup::pour_chute(small_chute(0.0), [](const std::string&) {}).particles;
  Particles first = packing, again = packing, other = packing;
  setup::give_random_velocities(first, 1.0, 1);
  setup::give_random_velocities(again, 1.0, 1);
  setup::give_random_velocities(other, 1.0, 2);
  double differ = 0.0;
  for (std::size_t i = 0; i < packing.n_owned; ++i) {
    EXPECT_EQ(norm(first.velocity[i] - again.velocity[i]), 0.0) << "particle " << i;
    differ += norm(first.velocity[i] - other.velocity[i]);
  }
  EXPECT_GT(differ / static_cast<double>(packing.n_owned), 0.5);  // about 2.3 for unit temperature
}

}  // namespace
}  // namespace bagnold
