// SPDX-License-Identifier: MIT
// Injected faults are caught by the numerical guards and named: a NaN in one particle, an
// overlap beyond the limit. (A time step far too large is tested on a whole chute, through the
// command line: a binary contact alone is stable up to dt = 2 t_c / pi.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "../support/test_scene.hpp"
#include "bagnold/dem/engine.hpp"
#include "bagnold/dem/guards.hpp"
#include "bagnold/setup/chute.hpp"

namespace bagnold {
namespace {

dem::State gas(std::size_t n, std::uint64_t seed) {
  dem::State s;
  s.box.lx = s.box.lz = 6.0;
  setup::insert_random(s, n, 0.3, seed);
  return s;
}

// The message of the NumericalFailure thrown within `steps` steps, or "" if none was.
std::string failure_within(dem::Engine& engine, const config::Scene& scene, const dem::State& s, int steps) {
  try {
    for (int n = 0; n < steps; ++n) {
      engine.step();
      dem::check_overlap(scene, s, engine.counters());
      dem::check_finite(scene, s);
    }
  } catch (const dem::NumericalFailure& e) {
    return e.what();
  }
  return "";
}

TEST(Guards, ACleanGasRaisesNothing) {
  const auto scene = test::linear_scene(2e5, 0.8, 0.5);
  dem::State s = gas(100, 3);
  dem::Engine engine(scene, s);
  engine.set_floor(0.0);
  EXPECT_EQ(failure_within(engine, scene, s, 500), "");
}

TEST(Guards, ANanInOneParticleIsNamed) {
  const auto scene = test::linear_scene(2e5, 0.8, 0.5);
  dem::State s = gas(100, 3);
  dem::Engine engine(scene, s);
  engine.set_floor(0.0);
  engine.step();
  s.particles.velocity[17].y = std::numeric_limits<double>::quiet_NaN();
  const std::string message = failure_within(engine, scene, s, 10);
  // The NaN may have reached a contact partner first: the named particle must be a bad one.
  std::uint64_t named = 0;
  ASSERT_EQ(std::sscanf(message.c_str(), "step %*d: particle %lu has a non-finite", &named), 1) << message;
  const auto& p = s.particles;
  const auto i = static_cast<std::size_t>(std::find(p.id.begin(), p.id.end(), named) - p.id.begin());
  ASSERT_LT(i, p.n_owned);
  EXPECT_FALSE(std::isfinite(p.position[i].x + p.position[i].y + p.position[i].z + p.velocity[i].x +
                             p.velocity[i].y + p.velocity[i].z));
  EXPECT_NE(message.find("run.dt_factor"), std::string::npos) << message;
}

TEST(Guards, AnOverlapBeyondTheLimitIsNamed) {
  const auto scene = test::linear_scene(2e5, 0.8, 0.5);
  dem::State s = gas(2, 1);
  s.particles.position[0] = {2.0, 3.0, 2.0};
  s.particles.position[1] = {2.9, 3.0, 2.0};  // 0.1 d deep, twice the limit
  s.gravity = {};
  dem::Engine engine(scene, s);
  const std::string message = failure_within(engine, scene, s, 1);
  EXPECT_NE(message.find("particles 0 and 1 overlap by 0.100 d (limit 0.05 d)"), std::string::npos) << message;
  EXPECT_NE(message.find("contact.k_n"), std::string::npos) << message;
}

}  // namespace
}  // namespace bagnold
