// SPDX-License-Identifier: MIT
// Q6 (Eq. 3-4) of perfect local structures: fcc 0.5745, hcp 0.4848, icosahedron 0.6633
// (Steinhardt, Nelson & Ronchetti 1983), a single bond 1; and the fcc value again through the
// sink for a periodic fcc crystal whose every particle touches its 12 neighbours.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bagnold/diagnostics/bulk.hpp"
#include "bagnold/diagnostics/q6.hpp"
#include "feed.hpp"
#include "../support/test_scene.hpp"

namespace bagnold::diagnostics {
namespace {

double q6_of(const std::vector<Vec3>& bonds) {
  Harmonics6 mean{};
  for (const Vec3& b : bonds) {
    const Harmonics6 y = harmonics6((1.0 / norm(b)) * b);
    for (std::size_t m = 0; m < mean.size(); ++m) mean[m] += y[m] / bonds.size();
  }
  return q6_from_mean(mean);
}

std::vector<Vec3> fcc_bonds() {
  std::vector<Vec3> out;
  for (int a = -1; a <= 1; a += 2)
    for (int b = -1; b <= 1; b += 2) {
      out.push_back({double(a), double(b), 0.0});
      out.push_back({double(a), 0.0, double(b)});
      out.push_back({0.0, double(a), double(b)});
    }
  return out;
}

TEST(Q6, PerfectStructures) {
  EXPECT_NEAR(q6_of(fcc_bonds()), 0.57452, 5e-5);

  // hcp: 6 in the plane, 3 above and 3 below in the same (eclipsed) positions.
  std::vector<Vec3> hcp;
  for (int k = 0; k < 6; ++k) hcp.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.0});
  const double r = 1.0 / std::sqrt(3.0), h = std::sqrt(2.0 / 3.0);
  for (int k = 0; k < 3; ++k) {
    const double phi = M_PI / 6 + k * 2 * M_PI / 3;
    hcp.push_back({r * std::cos(phi), r * std::sin(phi), h});
    hcp.push_back({r * std::cos(phi), r * std::sin(phi), -h});
  }
  EXPECT_NEAR(q6_of(hcp), 0.48476, 5e-5);

  // Icosahedron: the 12 cyclic permutations of (0, +-1, +-golden ratio).
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> ico;
  for (int a = -1; a <= 1; a += 2)
    for (int b = -1; b <= 1; b += 2) {
      ico.push_back({0.0, double(a), b * t});
      ico.push_back({double(a), b * t, 0.0});
      ico.push_back({b * t, 0.0, double(a)});
    }
  EXPECT_NEAR(q6_of(ico), 0.66332, 5e-5);

  EXPECT_NEAR(q6_of({{0.3, -0.2, 0.9}}), 1.0, 1e-12);
}

TEST(Q6, FccCrystalThroughTheSink) {
  // fcc with nearest-neighbour distance 0.99 d: every pair at that distance is a contact.
  const double a = 0.99 * std::sqrt(2.0);
  const int cells = 4;
  std::vector<Vec3> positions;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (Vec3 basis : {Vec3{0, 0, 0}, Vec3{0.5, 0.5, 0}, Vec3{0.5, 0, 0.5}, Vec3{0, 0.5, 0.5}})
          positions.push_back({a * (i + basis.x), 2.0 + a * (j + basis.y), a * (k + basis.z)});
  config::Scene scene = test::linear_scene(2e5, 0.8);
  scene.diagnostics.bulk = {0.0, 100.0};
  const double l = cells * a;
  dem::State s = test::state_with(positions, l, l);
  ChuteStatistics stats(scene, BinSpec{0.0, 1.0, 12, l, l});
  stats.begin_sample(s);
  // Minimum-image pairs in all three directions (the crystal is periodic in y for this test).
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t j = i + 1; j < positions.size(); ++j) {
      Vec3 r = positions[i] - positions[j];
      r.x -= l * std::round(r.x / l);
      r.y -= l * std::round(r.y / l);
      r.z -= l * std::round(r.z / l);
      if (norm(r) > 0.995) continue;
      contact::PairGeometry g{(1.0 / norm(r)) * r, norm(r), 1.0 - norm(r), 0.0, {}, {}};
      contact::PairForce f;
      f.f_n = 1.0;
      stats.contact(i, j, r, g, f, false);
    }
  stats.end_sample(s);
  stats.merge_sample([](std::vector<double>&) {});  // one rank
  const auto values = bulk_values(stats.reduce([](std::vector<double>&) {}).total(), stats.bins(),
                                  scene.resolved.dt, scene.diagnostics.bulk);
  EXPECT_NEAR(values[bulk_index("q6")], 0.57452, 5e-5);
  EXPECT_NEAR(values[bulk_index("coordination")], 12.0, 1e-12);
  EXPECT_NEAR(values[bulk_index("Z3plus")], 1.0, 1e-12);
}

}  // namespace
}  // namespace bagnold::diagnostics
