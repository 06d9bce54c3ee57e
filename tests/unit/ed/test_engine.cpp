// SPDX-License-Identifier: MIT
// The event-driven engine against brute force and conservation laws.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/packing.hpp"

using namespace bagnold;
using namespace bagnold::ed;

namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

Engine make_engine(std::size_t n, double phi, double e_n, double e_t, double shear_rate, std::uint64_t seed,
                   double tc_duration = 0.0) {
  const Packing packing = random_packing(n, phi, seed);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> v(n), w(n);
  Vec3 mean;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = {g(rng), g(rng), g(rng)};
    w[i] = 3.0 * Vec3{g(rng), g(rng), g(rng)};
    mean += (1.0 / n) * v[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    v[i] -= mean;
    v[i].x += shear_rate * (packing.positions[i].y - 0.5 * packing.length);
  }
  EngineParams params;
  params.length = packing.length;
  params.e_n = e_n;
  params.e_t = e_t;
  params.shear_rate = shear_rate;
  params.tc_duration = tc_duration;
  return Engine(params, packing.positions, v, w);
}

// Earliest contact over all pairs and every periodic image that can touch, by brute force.
double brute_force_next_contact(const Engine& e) {
  const double length = e.length();
  const double shift = e.lees_edwards().shift(e.time());
  double best = kForever;
  for (std::size_t i = 0; i < e.size(); ++i)
    for (std::size_t j = i + 1; j < e.size(); ++j)
      for (int iy = -1; iy <= 1; ++iy)
        for (int ix = -2; ix <= 2; ++ix)
          for (int iz = -1; iz <= 1; ++iz) {
            const Vec3 offset{ix * length + iy * shift, iy * length, iz * length};
            Vec3 dv = e.velocity(i) - e.velocity(j);
            dv.x -= iy * e.lees_edwards().image_velocity();
            best = std::min(best, time_to_contact(e.position(i) - e.position(j) - offset, dv, kDiameter));
          }
  return best;
}

double total_energy(const Engine& e) {
  double sum = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i)
    sum += 0.5 * kMass * norm2(e.velocity(i)) + 0.5 * kInertia * norm2(e.spin(i));
  return sum;
}

Vec3 total_peculiar_momentum(const Engine& e) {
  Vec3 p;
  for (std::size_t i = 0; i < e.size(); ++i) p += kMass * e.peculiar_velocity(i);
  return p;
}

}  // namespace

// The engine's next collision is the physically next contact: cells, windows sliding with the
// Lees–Edwards shift, the event tree and stale-event handling together miss nothing. Boxes of 4 and
// 5 cells per side make every cell a boundary cell.
TEST(Engine, NextCollisionMatchesBruteForceUnderShear) {
  for (const auto& [n, phi] : {std::pair<std::size_t, double>{60, 0.3}, {120, 0.35}, {40, 0.03}}) {
    Engine e = make_engine(n, phi, 0.8, 1.0, 1.0, 11);
    ASSERT_LE(e.cells_per_side(), phi > 0.1 ? 5 : 10);
    ASSERT_EQ(e.run(3000, kForever), RunStatus::ok);
    for (int check = 0; check < 150; ++check) {
      const double expected = e.time() + brute_force_next_contact(e);
      ASSERT_EQ(e.run(e.collisions() + 1, kForever), RunStatus::ok);
      ASSERT_NEAR(e.time(), expected, 1e-9 * (1.0 + expected)) << "check " << check;
      ASSERT_EQ(e.run(e.collisions() + 13, kForever), RunStatus::ok);  // move on a little
    }
    EXPECT_GT(e.stats().window_events, 0u);
    EXPECT_EQ(e.stats().time_reversals, 0u);
    EXPECT_EQ(e.find_overlap(), "");
  }
}

// The same in a dense box with interior cells (10 per side), where the two spheres of a collision
// predict afresh from one scan of their joint neighbourhood (CellGrid::pair_stencil).
TEST(Engine, NextCollisionMatchesBruteForceInADenseShearedBox) {
  Engine e = make_engine(1000, 0.5, 0.8, 1.0, 1.0, 5);
  ASSERT_GE(e.cells_per_side(), 8);
  ASSERT_EQ(e.run(20000, kForever), RunStatus::ok);
  for (int check = 0; check < 40; ++check) {
    const double expected = e.time() + brute_force_next_contact(e);
    ASSERT_EQ(e.run(e.collisions() + 1, kForever), RunStatus::ok);
    ASSERT_NEAR(e.time(), expected, 1e-9 * (1.0 + expected)) << "check " << check;
    ASSERT_EQ(e.run(e.collisions() + 997, kForever), RunStatus::ok);
  }
  EXPECT_EQ(e.stats().time_reversals, 0u);
  EXPECT_EQ(e.find_overlap(), "");
}

TEST(Engine, RoughElasticCollisionsConserveEnergyAndMomentum) {
  for (const double e_t : {1.0, -1.0}) {
    Engine e = make_engine(500, 0.45, 1.0, e_t, 0.0, 3);
    const double energy = total_energy(e);
    const Vec3 momentum = total_peculiar_momentum(e);
    ASSERT_EQ(e.run(200000, kForever), RunStatus::ok);
    EXPECT_NEAR(total_energy(e) / energy - 1.0, 0.0, 1e-11);  // round-off only
    EXPECT_NEAR(norm(total_peculiar_momentum(e) - momentum), 0.0, 1e-10);
    EXPECT_EQ(e.stats().time_reversals, 0u);
    EXPECT_LT(e.stats().largest_contact_error, 1e-12);
  }
}

namespace {

// Checks every passage through a sliding face: the image rule and the continuity of u'.
class CrossingChecker : public CollisionObserver {
 public:
  explicit CrossingChecker(const Engine& e) : e_(e) {}
  void on_collision(const CollisionRecord&) override {}
  void on_boundary_crossing(const BoundaryCrossing& c) override {
    const double length = e_.length(), gamma = e_.shear_rate();
    const int d = c.direction;
    ++(d > 0 ? up : down);
    EXPECT_EQ(c.shift, e_.lees_edwards().shift(c.time));
    EXPECT_NEAR(c.position_before.y, d > 0 ? length : 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(c.position_after.y, d > 0 ? 0.0 : length);
    double dx = c.position_after.x - (c.position_before.x - d * c.shift);
    dx -= length * std::nearbyint(dx / length);
    EXPECT_NEAR(dx, 0.0, 1e-12);
    EXPECT_GE(c.position_after.x, 0.0);
    EXPECT_LT(c.position_after.x, length);
    EXPECT_NEAR(c.velocity_after.x, c.velocity_before.x - d * gamma * length, 1e-12);
    EXPECT_EQ(c.velocity_after.y, c.velocity_before.y);
    EXPECT_EQ(c.velocity_after.z, c.velocity_before.z);
    const double u_before = c.velocity_before.x - gamma * (c.position_before.y - 0.5 * length);
    const double u_after = c.velocity_after.x - gamma * (c.position_after.y - 0.5 * length);
    EXPECT_NEAR(u_after, u_before, 1e-12);
  }
  int up = 0, down = 0;

 private:
  const Engine& e_;
};

}  // namespace

TEST(Engine, LeesEdwardsImagesConsistentAtEveryBoundaryCrossing) {
  for (const double gamma : {1.0, -0.5}) {
    Engine e = make_engine(500, 0.5, 0.8, 1.0, gamma, 5);
    const Vec3 momentum = total_peculiar_momentum(e);
    CrossingChecker checker(e);
    ASSERT_EQ(e.run(300000, kForever, &checker), RunStatus::ok);
    EXPECT_GT(checker.up, 100);
    EXPECT_GT(checker.down, 100);
    EXPECT_NEAR(norm(total_peculiar_momentum(e) - momentum), 0.0, 1e-9);  // u' continuous, collisions conserve
    EXPECT_EQ(e.stats().time_reversals, 0u);
    EXPECT_EQ(e.find_overlap(), "");
  }
}

// Renumbering keeps every prediction, so a sorted run follows the unsorted one to the last bit.
TEST(Engine, SortingByCellLeavesTheTrajectoryAlone) {
  Engine plain = make_engine(1000, 0.5, 0.8, 1.0, 1.0, 7);
  Engine sorted = make_engine(1000, 0.5, 0.8, 1.0, 1.0, 7);
  for (int round = 0; round < 5; ++round) {
    ASSERT_EQ(plain.run(plain.collisions() + 4000, kForever), RunStatus::ok);
    ASSERT_EQ(sorted.run(sorted.collisions() + 4000, kForever), RunStatus::ok);
    sorted.sort_by_cell();
  }
  ASSERT_EQ(sorted.time(), plain.time());
  std::vector<std::size_t> where(sorted.size());
  for (std::size_t k = 0; k < sorted.size(); ++k) where[static_cast<std::size_t>(sorted.id(k))] = k;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    ASSERT_EQ(plain.id(i), static_cast<std::int32_t>(i));
    const std::size_t k = where[i];
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_EQ(sorted.position(k)[axis], plain.position(i)[axis]) << i;
      ASSERT_EQ(sorted.velocity(k)[axis], plain.velocity(i)[axis]) << i;
      ASSERT_EQ(sorted.spin(k)[axis], plain.spin(i)[axis]) << i;
    }
  }
}

namespace {

Engine column_of_three(double e_n, double tc_duration) {
  EngineParams params;
  params.length = 10.0;
  params.e_n = e_n;
  params.e_t = -1.0;
  params.tc_duration = tc_duration;
  return Engine(params, {{2.0, 5.0, 5.0}, {5.0, 5.0, 5.0}, {8.0, 5.0, 5.0}},
                {{1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}}, std::vector<Vec3>(3));
}

}  // namespace

// Three spheres on a line collapse inelastically for e_n < 7 − 4√3 ≈ 0.072 (McNamara & Young,
// Phys. Fluids A 4, 496 (1992)); the TC model prevents it.
TEST(Engine, InelasticCollapseIsDetectedAndTheTcModelPreventsIt) {
  Engine collapsing = column_of_three(0.05, 0.0);
  EXPECT_EQ(collapsing.run(1000000, 100.0), RunStatus::inelastic_collapse);
  EXPECT_NE(collapsing.failure_message().find("inelastic collapse"), std::string::npos);
  EXPECT_LT(collapsing.collisions(), 10000u);

  Engine tc = column_of_three(0.05, 1e-3);
  EXPECT_EQ(tc.run(1000000, 100.0), RunStatus::ok);
  EXPECT_NEAR(tc.time(), 100.0, 1e-12);

  Engine elastic_enough = column_of_three(0.5, 0.0);  // above the threshold: finite collisions
  EXPECT_EQ(elastic_enough.run(1000000, 100.0), RunStatus::ok);
}

namespace {

// Counts, from the collisions as they happen, those the TC model must make elastic: either sphere
// collided less than tc before.
struct TcCounter : CollisionObserver {
  explicit TcCounter(std::size_t n, double tc) : last(n, -kForever), tc(tc) {}
  void on_collision(const CollisionRecord& c) override {
    elastic += c.time - last[c.i] < tc || c.time - last[c.j] < tc;
    last[c.i] = last[c.j] = c.time;
  }
  std::vector<double> last;
  double tc;
  std::uint64_t elastic = 0;
};

}  // namespace

// The engine's count of TC-elastic collisions (reported as the shear box's tc_elastic_fraction) is
// the rule applied to the collision record. Elastic spheres at rest, where the rule changes nothing:
// at tc a fifth of the mean free time τ the count is near the chance 1 − exp(−2 tc/τ) = 0.33 that
// either of two spheres collided within tc, were free flights independent and exponential (each
// sphere's first collision, 0.5 % of them, cannot be elastic).
TEST(Engine, TheTcCountIsTheRuleAppliedToEachCollision) {
  Engine probe = make_engine(500, 0.3, 1.0, 1.0, 0.0, 11);
  ASSERT_EQ(probe.run(50000, kForever), RunStatus::ok);
  const double tc = 0.2 * 500.0 * probe.time() / (2.0 * 50000.0);  // τ = N t / (2 collisions)
  Engine e = make_engine(500, 0.3, 1.0, 1.0, 0.0, 11, tc);
  TcCounter counter(500, tc);
  ASSERT_EQ(e.run(50000, kForever, &counter), RunStatus::ok);
  EXPECT_EQ(e.stats().tc_elastic, counter.elastic);
  EXPECT_NEAR(static_cast<double>(counter.elastic) / 50000.0, 0.33, 0.03);  // measured 0.315
}

TEST(Packing, RandomPackingAtPhiSixtyHasNoOverlap) {
  const Packing p = random_packing(3000, 0.60, 7);
  ASSERT_EQ(p.positions.size(), 3000u);
  EXPECT_NEAR(3000 * M_PI / 6.0 / std::pow(p.length, 3), 0.60, 1e-12);
  EngineParams params;
  params.length = p.length;
  Engine e(params, p.positions, std::vector<Vec3>(3000), std::vector<Vec3>(3000));
  EXPECT_EQ(e.find_overlap(), "");
}
