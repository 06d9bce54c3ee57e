// SPDX-License-Identifier: MIT
// The f(w_n) fit (Eqs. 7–9) on samples drawn from the two limits of Eq. 7.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/ed/wn_distribution.hpp"

using bagnold::ed::WnDistribution;

TEST(WnDistribution, GaussianPairsGiveTheElasticValues) {
  // Pairs with Gaussian normal velocity of variance 2T (T = 1) collide at rate ∝ w: the sampled w
  // is Rayleigh with scale √2. Expected α = (3/2)^(1/2), T_wn = 2, C = 0 (Eq. 10 at e_n = 1).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  WnDistribution f(1.0);
  for (int k = 0; k < 400000; ++k) f.add(std::sqrt(-4.0 * std::log(1.0 - u(rng))));
  const auto fit = f.fit(1.0);
  EXPECT_NEAR(fit.alpha, std::sqrt(1.5), 0.005);
  EXPECT_NEAR(fit.t_wn, 2.0, 0.02);
  EXPECT_NEAR(fit.c, 0.0, 0.03);
  const auto e = f.edges(1.0), d = f.density(1.0);
  double area = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) area += d[k] * (e[k + 1] - e[k]);
  EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(WnDistribution, ExponentialPairsGiveCOne) {
  // f = α e^{−αw} (C = 1): collisions sample w e^{−αw}, a Gamma(2, 1/α) variable.
  const double alpha = 1.6;
  std::mt19937_64 rng(6);
  std::exponential_distribution<double> ex(alpha);
  WnDistribution f(1.0);
  for (int k = 0; k < 400000; ++k) f.add(ex(rng) + ex(rng));
  const auto fit = f.fit(1.0);
  EXPECT_NEAR(fit.alpha, alpha, 0.01);
  EXPECT_NEAR(fit.c, 1.0, 0.05);
}
