// SPDX-License-Identifier: MIT
// A static packing under gravity carries its weight: -sigma_yy at height y is the weight of the
// particles above y per unit area (Eq. 1 with a static column), and with the gravity tilted,
// sigma_yx is the downslope weight above, so -sigma_yx/sigma_yy = tan theta (Eq. 2). A bin holds
// the average over its height, (1/w) integral of W(y) dy = m g sum_c clamp(y_c - y_0, 0, w) / (A w).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bagnold/dem/engine.hpp"
#include "bagnold/diagnostics/bulk.hpp"
#include "bagnold/setup/chute.hpp"
#include "feed.hpp"
#include "../support/test_scene.hpp"

namespace bagnold::diagnostics {
namespace {

// The bin average of the weight per area above height y of the flowing particles: the
// expected -sigma_yy for g = 1.
std::vector<double> weight_above(const Particles& p, const BinSpec& bins) {
  std::vector<double> out(bins.count, 0.0);
  for (std::size_t b = 0; b < bins.count; ++b) {
    const double y0 = b * bins.width;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (!p.frozen[i]) out[b] += kMass * std::clamp(p.position[i].y - bins.y_base - y0, 0.0, bins.width);
    out[b] /= bins.lx * bins.lz * bins.width;
  }
  return out;
}

TEST(StaticStress, HandBuiltColumnsCarryTheirWeight) {
  // Three columns of 12 particles on frozen particles, tilted gravity held by the contacts: the
  // contact between particle k and the one below carries the weight of the particles above it.
  const double theta = 23.0 * M_PI / 180.0;
  const double spacing = 0.97;
  const int per_column = 12;
  dem::State s;
  s.box.lx = 6.0;
  s.box.lz = 2.0;
  std::vector<std::size_t> below;
  for (int c = 0; c < 3; ++c) {
    const double x = 1.0 + 2.0 * c, foot = -0.5 - 0.15 * c;
    s.particles.add_owned(s.particles.size(), {x, foot, 1.0}, {}, {}, true);
    for (int k = 1; k <= per_column; ++k)
      s.particles.add_owned(s.particles.size(), {x, foot + k * spacing, 1.0});
  }
  config::Scene scene = test::linear_scene(2e5, 0.8);
  const BinSpec bins{0.0, 1.0, 14, s.box.lx, s.box.lz};
  ChuteStatistics stats(scene, bins);
  stats.begin_sample(s);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    if (s.particles.frozen[i]) continue;
    const double above = per_column - static_cast<double>(i % (per_column + 1)) + 1.0;
    // Force on i from the particle below: normal along +y, tangential up the slope.
    test::report(stats, s, i, i - 1, above * std::cos(theta), {-above * std::sin(theta), 0.0, 0.0});
  }
  stats.end_sample(s);
  stats.merge_sample([](std::vector<double>&) {});  // one rank
  const Profiles p = compute_profiles(stats.reduce([](std::vector<double>&) {}).total(), bins, 1.0);
  const std::vector<double> w = weight_above(s.particles, bins);
  for (std::size_t b = 0; b < 11; ++b) {
    EXPECT_NEAR(-p.sigma[b][4], std::cos(theta) * w[b], 1e-12 * w[b]) << "bin " << b;
    EXPECT_NEAR(p.sigma[b][3], std::sin(theta) * w[b], 1e-12 * w[b]) << "bin " << b;
    EXPECT_NEAR(-p.sigma[b][3] / p.sigma[b][4], std::tan(theta), 1e-12) << "bin " << b;
  }
}

TEST(StaticStress, PouredPackingCarriesItsWeight) {
  // 250 particles poured on a 2-layer base, vertical gravity, settled further, then sampled.
  config::Scene scene = test::linear_scene(2e4, 0.3);
  scene.particles.count = 250;
  scene.box.base_x = scene.box.base_z = 4.0;
  scene.chute.angle_deg = 0.0;
  dem::State s = setup::pour_chute(scene, [](const std::string&) {});
  dem::Engine engine(scene, s);
  for (int k = 0; k < 10000; ++k) engine.step();
  const BinSpec bins = chute_bins(scene, base_top(s.particles));
  ChuteStatistics stats(scene, bins);
  // Samples spread over many periods of the column's residual bounce on the base.
  for (int k = 0; k < 40; ++k) {
    for (int q = 0; q < 500; ++q) engine.step();
    stats.begin_sample(s);
    engine.step(&stats);
    stats.end_sample(s);
    stats.merge_sample([](std::vector<double>&) {});  // one rank
  }
  ASSERT_LT(setup::kinetic_energy_per_particle(s.particles), 1e-5);
  const Profiles p =
      compute_profiles(stats.reduce([](std::vector<double>&) {}).total(), bins, scene.resolved.dt);
  const std::vector<double> w = weight_above(s.particles, bins);
  double top = 0.0;
  for (std::size_t i = 0; i < s.particles.n_owned; ++i)
    top = std::max(top, s.particles.position[i].y - bins.y_base);
  std::size_t checked = 0;
  for (std::size_t b = 0; b < bins.count; ++b) {
    if (bins.centre(b) > top - 3.0) break;  // 3 d of weight above at least
    EXPECT_NEAR(-p.sigma[b][4], w[b], 0.01 * w[b]) << "bin " << b;
    ++checked;
  }
  EXPECT_GE(checked, 8u);
}

}  // namespace
}  // namespace bagnold::diagnostics
