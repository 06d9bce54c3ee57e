// SPDX-License-Identifier: MIT
// Two spheres colliding head on (or obliquely) in free space, integrated by the engine, against
// the analytic binary collision of Appendix A (A6, A7) and against a fine integration of A8.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/test_scene.hpp"
#include "bagnold/dem/engine.hpp"

namespace bagnold {
namespace {

struct Collision {
  double contact_time = 0;  // from first to last overlap, crossings interpolated linearly
  double restitution = 0;   // -v_n after / v_n before
  Vec3 v_after_i, w_after_i;
};

// Sphere 0 at the origin, sphere 1 approaching along -x with speed v0 (offset b in y).
Collision collide(const config::Scene& scene, double v0, double b = 0.0, Vec3 w0 = {}) {
  dem::State s;
  s.box.lx = s.box.lz = 50.0;
  s.gravity = {};
  const double gap = 0.01;
  s.particles.add_owned(0, {20.0, 20.0, 20.0}, {}, w0);
  s.particles.add_owned(1, {20.0 + std::sqrt(1.0 - b * b) + gap, 20.0 + b, 20.0}, {-v0, 0, 0});
  dem::Engine engine(scene, s);
  const double dt = engine.dt();
  auto overlap = [&] { return 1.0 - norm(s.particles.position[1] - s.particles.position[0]); };
  auto normal_velocity = [&] {
    const Vec3 r = s.particles.position[1] - s.particles.position[0];
    return dot(s.particles.velocity[1] - s.particles.velocity[0], (1.0 / norm(r)) * r);
  };
  // Particles are reordered at rebuilds: find them by id.
  auto by_id = [&](std::uint64_t id) { return s.particles.id[0] == id ? 0u : 1u; };
  double prev = overlap(), t_start = -1, t_end = -1, vn_before = normal_velocity();
  for (int n = 0; n < 200000 && t_end < 0; ++n) {
    engine.step();
    const double now = overlap();
    if (prev <= 0 && now > 0) t_start = s.time - dt * now / (now - prev);
    if (prev > 0 && now <= 0) t_end = s.time - dt * now / (now - prev);
    prev = now;
  }
  Collision c;
  c.contact_time = t_end - t_start;
  const double vn_after = by_id(1) == 1 ? normal_velocity() : -normal_velocity();
  c.restitution = -vn_after / vn_before;
  c.v_after_i = s.particles.velocity[by_id(0)];
  c.w_after_i = s.particles.spin[by_id(0)];
  return c;
}

TEST(BinaryCollision, LinearContactTimeAndRestitutionMatchA6A7) {
  for (double k : {2e5, 2e6, 2e7, 2e8}) {
    for (double e : {0.5, 0.6, 0.7, 0.8, 0.9}) {
      const auto scene = test::linear_scene(k, e, std::nullopt);
      const auto c = collide(scene, 1.0);
      EXPECT_NEAR(c.contact_time / scene.resolved.t_c, 1.0, 0.005) << "k_n " << k << " e_n " << e;
      EXPECT_NEAR(c.restitution / e, 1.0, 0.005) << "k_n " << k << " e_n " << e;
    }
  }
}

// The paper's gamma_n (PARAMETERS.md Table II) give the printed e_n in a collision.
TEST(BinaryCollision, TableTwoDampingGivesPrintedRestitution) {
  struct Row { double k, gamma, e; };
  for (const Row r : {Row{2e5, 89.62, 0.8}, Row{2e8, 2834.01, 0.8}, Row{2e6, 134.07, 0.9},
                      Row{2e7, 2725.30, 0.5}, Row{2e5, 203.01, 0.6}}) {
    config::Scene scene;
    scene.contact.k_n = r.k;
    scene.contact.gamma_n = r.gamma;
    config::resolve(scene);
    EXPECT_NEAR(collide(scene, 1.0).restitution, r.e, 0.005 * r.e) << "k_n " << r.k;
  }
}

// Hertz (A8): the reduced coordinate obeys delta'' = -(2/m) delta^1/2 (k delta + gamma m_eff
// delta'); integrated here with RK4 at dt = t_c / 20000 as the reference.
double hertz_reference_restitution(double k, double gamma, double v0) {
  auto acc = [&](double d, double v) { return -2.0 * std::sqrt(d) * (k * d + 0.5 * gamma * v); };
  double d = 0, v = v0;
  const double h = 1e-8 / std::sqrt(std::sqrt(k));
  while (true) {
    auto f = [&](double dd, double vv) { return std::pair{vv, acc(std::max(dd, 0.0), vv)}; };
    auto [k1x, k1v] = f(d, v);
    auto [k2x, k2v] = f(d + 0.5 * h * k1x, v + 0.5 * h * k1v);
    auto [k3x, k3v] = f(d + 0.5 * h * k2x, v + 0.5 * h * k2v);
    auto [k4x, k4v] = f(d + h * k3x, v + h * k3v);
    d += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d <= 0) return -v / v0;
  }
}

TEST(BinaryCollision, HertzRestitutionAgainstImpactVelocity) {
  const double k = 2e5, gamma = 275;
  const auto scene = test::hertz_scene(k, gamma, std::nullopt);
  double previous = 1.0;
  for (double v0 : {0.1, 0.3, 1.0, 3.0}) {
    const double reference = hertz_reference_restitution(k, gamma, v0);
    const double measured = collide(scene, v0).restitution;
    EXPECT_NEAR(measured, reference, 0.01 * reference) << "v0 " << v0;
    // The damping term sqrt(delta) gamma v weighs more in deeper, faster impacts: e_n falls.
    EXPECT_LT(reference, previous);
    previous = reference;
  }
}

}  // namespace
}  // namespace bagnold
