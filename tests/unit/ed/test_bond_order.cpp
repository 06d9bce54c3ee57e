// SPDX-License-Identifier: MIT
// Q6 (Eqs. 3–4) of known bond sets (Steinhardt, Nelson & Ronchetti, PRB 28, 784 (1983)).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bagnold/ed/bond_order.hpp"

using namespace bagnold;
using bagnold::ed::BondOrder;

TEST(BondOrder, SingleDirectionSimpleCubicFccAndIsotropic) {
  BondOrder one;
  one.add({0.6, 0.0, 0.8});
  EXPECT_NEAR(one.q6(), 1.0, 1e-12);

  BondOrder sc;
  for (const Vec3 n : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1}})
    sc.add(n);
  EXPECT_NEAR(sc.q6(), 0.353553, 1e-6);

  BondOrder fcc;
  const double s = 1.0 / std::sqrt(2.0);
  for (int a = -1; a <= 1; a += 2)
    for (int b = -1; b <= 1; b += 2) {
      fcc.add({a * s, b * s, 0.0});
      fcc.add({a * s, 0.0, b * s});
      fcc.add({0.0, a * s, b * s});
    }
  EXPECT_NEAR(fcc.q6(), 0.574524, 1e-6);

  BondOrder random;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 100000; ++k) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    random.add((1.0 / norm(v)) * v);
  }
  EXPECT_LT(random.q6(), 0.01);  // ~ (number of bonds)^(-1/2)
}
