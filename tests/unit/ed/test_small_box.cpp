// SPDX-License-Identifier: MIT
// Boxes of 4 and 5 cells per side, where the four-cell window of a sliding face spans more than half
// the box (cell_grid.hpp): every collision of the engine is checked against an O(N²) prediction over
// all periodic images, from the engine's own state just before it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "bagnold/ed/engine.hpp"
#include "bagnold/ed/packing.hpp"

using namespace bagnold;
using namespace bagnold::ed;

namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

Engine sheared_box(std::size_t n, double phi, std::uint64_t seed) {
  const Packing packing = random_packing(n, phi, seed);
  std::mt19937_64 rng(seed + 1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> v(n), w(n);
  Vec3 mean;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = Vec3{g(rng), g(rng), g(rng)};
    w[i] = 3.0 * Vec3{g(rng), g(rng), g(rng)};
    mean += (1.0 / static_cast<double>(n)) * v[i];
  }
  // No mean motion in y: the box would drift through the shear profile, ⟨u'_x⟩ falling at γ̇ ⟨v_y⟩.
  for (std::size_t i = 0; i < n; ++i) {
    v[i] -= mean;
    v[i].x += packing.positions[i].y - 0.5 * packing.length;  // γ̇ = 1
  }
  EngineParams params;
  params.length = packing.length;
  params.e_n = 0.8;
  params.e_t = 1.0;
  params.shear_rate = 1.0;
  return Engine(params, packing.positions, v, w);
}

struct Contact {
  double time = kForever;
  std::size_t i = 0, j = 0;
  double closest = kForever;  // smallest pair distance now, over every image
};

// Every pair, every image that can touch: y images −1…1 (with the Lees–Edwards shift and velocity
// jump), x images −2…2 (the shift adds up to one box length), z images −1…1.
Contact brute_force(const Engine& e) {
  const double length = e.length();
  const double shift = e.lees_edwards().shift(e.time());
  Contact best;
  for (std::size_t i = 0; i < e.size(); ++i)
    for (std::size_t j = i + 1; j < e.size(); ++j)
      for (int iy = -1; iy <= 1; ++iy)
        for (int ix = -2; ix <= 2; ++ix)
          for (int iz = -1; iz <= 1; ++iz) {
            const Vec3 dr = e.position(i) - e.position(j) - Vec3{ix * length + iy * shift, iy * length, iz * length};
            Vec3 dv = e.velocity(i) - e.velocity(j);
            dv.x -= iy * e.lees_edwards().image_velocity();
            best.closest = std::min(best.closest, norm(dr));
            const double tau = time_to_contact(dr, dv, kDiameter);
            if (e.time() + tau < best.time) best = {e.time() + tau, i, j, best.closest};
          }
  return best;
}

struct LastCollision : CollisionObserver {
  CollisionRecord record;
  void on_collision(const CollisionRecord& r) override { record = r; }
};

}  // namespace

// φ = 0.2, N = 30, 48, 64: the boxes of issue 18, whose runs all ended in overlaps of 0.35–0.96 d.
// 60000 collisions at N = 30 (4 cells per side; 4000 per particle, where the old image rule
// missed a collision after 4.5×10^4), 4000 at N = 48 and 64 (5 cells), every one the brute-force next
// contact: same pair, same time to 1e-9, and no pair ever closer than σ (1 − 1e-9).
TEST(SmallBox, EveryCollisionIsTheBruteForceNextContact) {
  for (const auto& [n, collisions] : {std::pair<std::size_t, int>{30, 60000}, {48, 4000}, {64, 4000}}) {
    Engine e = sheared_box(n, 0.2, 1);
    ASSERT_LE(e.cells_per_side(), 5) << n;
    LastCollision last;
    for (int k = 0; k < collisions; ++k) {
      const Contact expected = brute_force(e);
      ASSERT_GT(expected.closest, 1.0 - 1e-9) << "N " << n << ", before collision " << k;
      ASSERT_EQ(e.run(e.collisions() + 1, kForever, &last), RunStatus::ok) << e.failure_message();
      const auto a = static_cast<std::size_t>(last.record.i), b = static_cast<std::size_t>(last.record.j);
      const std::size_t i = std::min(a, b), j = std::max(a, b);
      ASSERT_NEAR(last.record.time, expected.time, 1e-9 * (1.0 + expected.time)) << "N " << n << ", collision " << k;
      ASSERT_EQ(i, expected.i) << "N " << n << ", collision " << k;
      ASSERT_EQ(j, expected.j) << "N " << n << ", collision " << k;
    }
    EXPECT_GT(e.stats().window_events, 40u);
    EXPECT_EQ(e.stats().time_reversals, 0u);
  }
}

// Long runs of the same boxes: a missed collision shows as a later one at a distance below σ, which
// stops the run as an overlap.
TEST(SmallBox, LongRunsHaveNoOverlap) {
  for (const std::size_t n : {30u, 48u, 64u})
    for (const std::uint64_t seed : {1u, 2u}) {
      Engine e = sheared_box(n, 0.2, seed);
      ASSERT_EQ(e.run(400000, kForever), RunStatus::ok) << "N " << n << ", seed " << seed << ": " << e.failure_message();
      EXPECT_EQ(e.find_overlap(), "");
      EXPECT_LT(e.stats().largest_contact_error, 1e-10);
    }
}
