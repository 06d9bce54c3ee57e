// SPDX-License-Identifier: MIT
// The binary collision of Sec. II and the contact-time prediction, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bagnold/ed/collision_rule.hpp"
#include "bagnold/ed/contact_scan.hpp"
#include "bagnold/ed/engine.hpp"

using namespace bagnold;
using namespace bagnold::ed;

namespace {

Vec3 contact_velocity(const Vec3& n, const Vec3& dv, const Vec3& spin_sum) {
  return dv - 0.5 * kDiameter * cross(spin_sum, n);
}

double kinetic_energy(const Vec3& v1, const Vec3& v2, const Vec3& w1, const Vec3& w2) {
  return 0.5 * kMass * (norm2(v1) + norm2(v2)) + 0.5 * kInertia * (norm2(w1) + norm2(w2));
}

struct Pair {
  Vec3 v1, v2, w1, w2;
};

Pair apply(const Pair& p, const CollisionOutcome& out) {
  return {p.v1 + out.impulse, p.v2 - out.impulse, p.w1 + out.spin_change, p.w2 + out.spin_change};
}

const Vec3 kNormal = (1.0 / std::sqrt(14.0)) * Vec3{1.0, 2.0, -3.0};
const Pair kBefore{{0.3, -1.2, 0.7}, {-0.4, 0.9, 0.2}, {1.5, -0.3, 2.0}, {-0.6, 0.8, 0.1}};

}  // namespace

TEST(CollisionRule, ReversesNormalAndTangentialContactVelocityByRestitution) {
  for (const double e_n : {0.0, 0.5, 0.8, 1.0})
    for (const double e_t : {-1.0, -0.3, 0.4, 1.0}) {
      const Vec3 dv = kBefore.v1 - kBefore.v2;
      const Vec3 g = contact_velocity(kNormal, dv, kBefore.w1 + kBefore.w2);
      const CollisionOutcome out = collide_rough_spheres(kNormal, dv, kBefore.w1 + kBefore.w2, kDiameter, e_n, e_t);
      const Pair after = apply(kBefore, out);
      const Vec3 g2 = contact_velocity(kNormal, after.v1 - after.v2, after.w1 + after.w2);
      const double gn = dot(g, kNormal), gn2 = dot(g2, kNormal);
      EXPECT_NEAR(gn2, -e_n * gn, 1e-14);  // Sec. II normal rule
      const Vec3 gt = g - gn * kNormal, gt2 = g2 - gn2 * kNormal;
      EXPECT_NEAR(norm(gt2 + e_t * gt), 0.0, 1e-14);  // Sec. II tangential rule
      EXPECT_NEAR(out.normal_speed, -dot(dv, kNormal), 1e-15);
      // Momentum and angular momentum about the contact point are conserved.
      EXPECT_NEAR(norm(after.v1 + after.v2 - kBefore.v1 - kBefore.v2), 0.0, 1e-15);
      const Vec3 l_before = kInertia * (kBefore.w1 + kBefore.w2) +
                            0.5 * kDiameter * cross(kNormal, kMass * (kBefore.v1 - kBefore.v2));
      const Vec3 l_after = kInertia * (after.w1 + after.w2) + 0.5 * kDiameter * cross(kNormal, kMass * (after.v1 - after.v2));
      EXPECT_NEAR(norm(l_after - l_before), 0.0, 1e-14);
      // The reported dissipation is the energy actually lost.
      const double lost = kinetic_energy(kBefore.v1, kBefore.v2, kBefore.w1, kBefore.w2) -
                          kinetic_energy(after.v1, after.v2, after.w1, after.w2);
      EXPECT_NEAR(out.dissipated, lost, 1e-14);
      if (e_n == 1.0 && std::abs(e_t) == 1.0) {
        EXPECT_NEAR(lost, 0.0, 1e-14);
      }
    }
}

TEST(CollisionRule, SmoothSpheresKeepTheirSpin) {
  const Vec3 dv = kBefore.v1 - kBefore.v2;
  const CollisionOutcome out = collide_rough_spheres(kNormal, dv, kBefore.w1 + kBefore.w2, kDiameter, 0.7, -1.0);
  EXPECT_NEAR(norm(out.spin_change), 0.0, 1e-15);
  EXPECT_NEAR(norm(cross(out.impulse, kNormal)), 0.0, 1e-15);  // purely normal impulse
  EXPECT_NEAR(dot(out.impulse, kNormal), 0.5 * 1.7 * out.normal_speed, 1e-15);  // m_eff (1 + e_n) w_n
}

TEST(ContactTime, HeadOnGrazingMissAndGrowth) {
  EXPECT_DOUBLE_EQ(time_to_contact({3.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 1.0), 2.0);
  // Offset b = 0.6: contact when the x gap is sqrt(1 − 0.36) = 0.8.
  EXPECT_NEAR(time_to_contact({3.0, 0.6, 0.0}, {-2.0, 0.0, 0.0}, 1.0), (3.0 - 0.8) / 2.0, 1e-15);
  EXPECT_TRUE(std::isinf(time_to_contact({3.0, 1.01, 0.0}, {-2.0, 0.0, 0.0}, 1.0)));  // misses
  EXPECT_TRUE(std::isinf(time_to_contact({3.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1.0)));    // recedes
  EXPECT_EQ(time_to_contact({0.999, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 1.0), 0.0);          // overlapping, approaching
  EXPECT_TRUE(std::isinf(time_to_contact({0.999, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1.0)));  // overlapping, receding
  // At rest, diameter 0.5 growing at 0.1: the gap 2 − 0.5 closes at t = 15.
  EXPECT_NEAR(time_to_contact({2.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.5, 0.1), 15.0, 1e-12);
  EXPECT_NEAR(time_to_contact({3.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 1.0, 0.0), 2.0, 1e-15);
}

// The branch-free fixed-diameter form (the engine's vector loop) against the general one at g = 0,
// over pairs far apart, near contact and touching by round-off, approaching and receding; and a
// particle tested against itself (dr = dv = 0) never meets it.
TEST(ContactTime, BranchFreeFormAgreesWithTheGeneralOne) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200000; ++k) {
    const Vec3 dir = Vec3{u(rng), u(rng), u(rng)};
    const double scale = k % 3 == 0 ? 1.0 + 1e-15 * u(rng) : (k % 3 == 1 ? 1.0 + 0.1 * std::abs(u(rng)) : 3.0);
    const Vec3 dr = (scale / norm(dir)) * dir;
    const Vec3 dv = Vec3{u(rng), u(rng), u(rng)};
    const double general = time_to_contact(dr, dv, 1.0, 0.0);
    const double branch_free = time_to_contact(dr, dv, 1.0);
    if (std::isinf(general))
      ASSERT_TRUE(std::isinf(branch_free)) << k;
    else
      ASSERT_NEAR(branch_free, general, 1e-12 * (1.0 + general)) << k;
  }
  EXPECT_TRUE(std::isinf(time_to_contact({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1.0)));
  EXPECT_TRUE(std::isinf(time_to_contact({1e-17, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1.0)));
}

TEST(Engine, TwoParticleCollisionFollowsTheRuleAtTheAnalyticTime) {
  EngineParams params;
  params.length = 10.0;
  params.e_n = 0.8;
  params.e_t = 1.0;
  const Vec3 v1{1.0, 0.1, 0.0}, v2{-1.0, 0.0, 0.0}, w1{0.0, 0.0, 3.0}, w2{1.0, 0.0, 0.0};
  Engine engine(params, {{4.0, 5.0, 5.0}, {6.0, 5.3, 5.0}}, {v1, v2}, {w1, w2});
  ASSERT_EQ(engine.run(1, 1e9), RunStatus::ok);
  ASSERT_EQ(engine.collisions(), 1u);
  // Separation (−2 + 2t, −0.3 + 0.1 t, 0) reaches length 1: 4.01 t² − 8.06 t + 3.09 = 0.
  const double t_contact = (8.06 - std::sqrt(8.06 * 8.06 - 4.0 * 4.01 * 3.09)) / (2.0 * 4.01);
  EXPECT_NEAR(engine.time(), t_contact, 1e-12);
  const Vec3 dr = Vec3{-2.0, -0.3, 0.0} + t_contact * (v1 - v2);
  const Vec3 n = (1.0 / norm(dr)) * dr;
  const CollisionOutcome expected = collide_rough_spheres(n, v1 - v2, w1 + w2, kDiameter, 0.8, 1.0);
  EXPECT_NEAR(norm(engine.velocity(0) - (v1 + expected.impulse)), 0.0, 1e-12);
  EXPECT_NEAR(norm(engine.velocity(1) - (v2 - expected.impulse)), 0.0, 1e-12);
  EXPECT_NEAR(norm(engine.spin(0) - (w1 + expected.spin_change)), 0.0, 1e-12);
  EXPECT_NEAR(norm(engine.spin(1) - (w2 + expected.spin_change)), 0.0, 1e-12);
}

// The vector scan (contact_scan.hpp) against a plain loop over the same candidates: every range of
// an unaligned start and length (the masked last chunk), ties resolved to the lowest slot, the bound
// respected, and Images::all scans equal to a scan of the nearest Lees–Edwards images placed by hand.
TEST(ContactScan, EarliestMatchesAPlainScan) {
  constexpr int count = 23;
  const double length = 6.0, shift = 1.7, image_velocity = 6.0;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::int32_t> index(count + kLanes);
  std::vector<double> x(count + kLanes), y(x), z(x), vx(x), vy(x), vz(x), times(x);
  const Vec3 r{0.2, 5.8, 0.1}, v{0.3, 0.5, -0.2};  // near the top face and the x and z faces
  std::vector<double> plain(count);
  for (int m = 0; m < count; ++m) {
    // An image near r, stored in the box as a window scan would see it.
    Vec3 d{1.6 * u(rng), 1.6 * u(rng), 1.6 * u(rng)}, w{u(rng), u(rng), u(rng)};
    if (m == 7 || m == 15) d = {1.5, 0.0, 0.0}, w = {0.0, 0.0, 0.0};  // a tie
    Vec3 p = r + d, q = w;
    plain[m] = time_to_contact(r - p, v - q, 1.0);
    if (p.y >= length) p.y -= length, p.x -= shift, q.x -= image_velocity;
    p.x -= length * std::floor(p.x / length);
    p.z -= length * std::floor(p.z / length);
    index[m] = m, x[m] = p.x, y[m] = p.y, z[m] = p.z, vx[m] = q.x, vy[m] = q.y, vz[m] = q.z;
  }
  const CandidateArrays c{index.data(), x.data(), y.data(), z.data(), vx.data(), vy.data(), vz.data()};
  const ImageFrame frame{length, shift, image_velocity, r, 0.0};  // anchored at r: the images nearest r
  for (const double bound : {std::numeric_limits<double>::infinity(), 0.8})
    for (int begin = 0; begin < 6; ++begin)
      for (int end = begin; end <= count; ++end) {
        contact_times<Images::all, false>(-1, r, v, c, begin, end, 1.0, 0.0, frame, times.data());
        const EarliestContact e = earliest(times.data(), begin, end, bound);
        int want = -1;
        double best = bound;
        for (int m = begin; m < end; ++m) {
          if (std::isinf(plain[m])) EXPECT_EQ(times[m], plain[m]) << m;
          else EXPECT_NEAR(times[m], plain[m], 1e-12 * (1.0 + plain[m])) << m;
          if (times[m] < best) best = times[m], want = m;
        }
        ASSERT_EQ(e.slot, want) << begin << " " << end;
        ASSERT_EQ(e.time, best);
      }
}
