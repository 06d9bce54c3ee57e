// SPDX-License-Identifier: MIT
// Two spheres colliding head on (or obliquely) in free space, integrated by the engine, against
// the analytic binary collision of Appendix A (A6, A7) and against a fine integration of A8.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/test_scene.hpp"
#include "bagnold/dem/binary_collision.hpp"

namespace bagnold {
namespace {

using dem::collide;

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

// The integration check of a run (summary.json "integration"): the reference step reproduces
// A6-A7; the linear law has no scale of its own, so the error depends on dt / t_c alone; up to
// dt = 0.4 t_c velocity Verlet with a velocity-dependent dashpot takes energy out of a collision
// (e_n too low), and near dt = 2 t_c / pi, where the bare oscillator turns unstable, it adds some.
TEST(IntegrationCheck, ReferenceIsA6A7AndErrorDependsOnDtOverTcAlone) {
  for (double k : {2e5, 2e8}) {
    const auto check = dem::integration_check(test::linear_scene(k, 0.8, 0.5, 0.02));
    EXPECT_NEAR(check.restitution_reference, 0.8, 1e-4) << "k_n " << k;
    EXPECT_NEAR(check.contact_time_reference / test::linear_scene(k, 0.8).resolved.t_c, 1.0, 1e-4);
    EXPECT_NEAR(check.restitution_error(), -5e-4, 2e-4) << "k_n " << k;
  }
  for (double f : {0.05, 0.2, 0.4}) {
    const double soft = dem::integration_check(test::linear_scene(2e5, 0.8, 0.5, f)).restitution_error();
    const double stiff = dem::integration_check(test::linear_scene(2e8, 0.8, 0.5, f)).restitution_error();
    EXPECT_NEAR(soft, stiff, 1e-6) << "dt_factor " << f;
  }
}

TEST(IntegrationCheck, LargeStepsDampThenInjectEnergy) {
  double previous = 0.0;
  for (double f : {0.02, 0.05, 0.1, 0.2, 0.3, 0.4}) {
    const double error = dem::integration_check(test::linear_scene(2e5, 0.8, 0.5, f)).restitution_error();
    EXPECT_LT(error, previous) << "dt_factor " << f;
    previous = error;
  }
  EXPECT_NEAR(previous, -0.09, 0.01);
  EXPECT_GT(dem::integration_check(test::linear_scene(2e5, 0.8, 0.5, 0.6)).restitution_error(), 0.1);
}

}  // namespace
}  // namespace bagnold
