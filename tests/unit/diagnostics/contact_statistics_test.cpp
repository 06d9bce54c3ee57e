// SPDX-License-Identifier: MIT
// A hand-built set of 8 particles and 7 contacts with known forces: exact coordination number,
// Z_n, force ratio and force cosine (Sec. III.A, Figs. 5-10, 25-27).
#include <gtest/gtest.h>

#include "bagnold/diagnostics/bulk.hpp"
#include "feed.hpp"
#include "../support/test_scene.hpp"

namespace bagnold::diagnostics {
namespace {

TEST(ContactStatistics, HandBuiltConfiguration) {
  // Particle 0 touches 1 (+x), 2 (+z), 3 (-x); particle 4 touches 5 (-x) and 6 (+x); 7 is alone.
  // All centres at y = 0.5, in bin 0.
  dem::State s = test::state_with({{5.0, 0.5, 5.0}, {5.9, 0.5, 5.0}, {5.0, 0.5, 5.9}, {4.1, 0.5, 5.0},
                                   {10.0, 0.5, 5.0}, {9.1, 0.5, 5.0}, {10.9, 0.5, 5.0}, {15.0, 0.5, 5.0}});
  config::Scene scene = test::linear_scene(2e5, 0.8);
  scene.diagnostics.bulk = {0.0, 1.0};
  ChuteStatistics stats(scene, BinSpec{0.0, 1.0, 4, 20.0, 10.0});
  stats.begin_sample(s);
  test::report(stats, s, 0, 1, 3.0);                     // force on 0: (-3, 0, 0)
  test::report(stats, s, 0, 2, 2.0);                     // (0, 0, -2)
  test::report(stats, s, 3, 0, 1.0);                     // on 0: (1, 0, 0) (pair reported from 3)
  test::report(stats, s, 4, 5, 1.0);                     // on 4: (1, 0, 0)
  test::report(stats, s, 4, 6, 0.4, {0.0, 0.0, 0.3});    // on 4: (-0.4, 0, 0.3), |F| = 0.5
  stats.end_sample(s);
  stats.merge_sample([](std::vector<double>&) {});  // one rank

  const auto v = bulk_values(stats.reduce([](std::vector<double>&) {}).total(), stats.bins(),
                             scene.resolved.dt, scene.diagnostics.bulk);
  EXPECT_NEAR(v[bulk_index("coordination")], 10.0 / 8.0, 1e-12);
  EXPECT_NEAR(v[bulk_index("Z0")], 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(v[bulk_index("Z1")], 5.0 / 8.0, 1e-12);
  EXPECT_NEAR(v[bulk_index("Z2")], 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(v[bulk_index("Z3plus")], 1.0 / 8.0, 1e-12);
  // Particle 0: F_1 = (-3,0,0), F_2 = (0,0,-2): ratio 2/3, cosine 0.
  // Particle 4: F_1 = (1,0,0), F_2 = (-0.4,0,0.3): ratio 1/2, cosine -0.8.
  EXPECT_NEAR(v[bulk_index("force_ratio")], (2.0 / 3.0 + 0.5) / 2.0, 1e-12);
  EXPECT_NEAR(v[bulk_index("force_cosine")], (0.0 - 0.8) / 2.0, 1e-12);
}

// The force-ratio variants on one particle with three contacts: (a) 3 along +x from a flowing
// partner, (b) a base particle's push of 2 along -y with a tangential 1.5 along x, (c) a
// separating partner pulling with F_n = -0.5 along -z (the tensile end of a damped contact).
TEST(ContactStatistics, ForceRatioVariants) {
  dem::State s = test::state_with({{5.0, 2.0, 5.0}, {4.1, 2.0, 5.0}, {5.0, 2.9, 5.0}, {5.0, 2.0, 4.1}});
  s.particles.frozen[2] = 1;
  config::Scene scene = test::linear_scene(2e5, 0.8);
  scene.diagnostics.bulk = {0.0, 4.0};
  ChuteStatistics stats(scene, BinSpec{0.0, 1.0, 4, 20.0, 10.0});
  stats.begin_sample(s);
  test::report(stats, s, 0, 1, 3.0);                   // on 0: (3, 0, 0)
  test::report(stats, s, 0, 2, 2.0, {1.5, 0.0, 0.0});  // on 0: (1.5, -2, 0), |F| = 2.5
  test::report(stats, s, 0, 3, -0.5);                  // on 0: (0, 0, -0.5)
  stats.end_sample(s);
  stats.merge_sample([](std::vector<double>&) {});  // one rank
  stats.close_block();
  stats.begin_sample(s);
  test::report(stats, s, 0, 1, 3.0);
  test::report(stats, s, 0, 2, 2.0, {1.5, 0.0, 0.0});
  test::report(stats, s, 0, 3, -0.5);
  stats.end_sample(s);
  stats.merge_sample([](std::vector<double>&) {});  // one rank
  stats.close_block();
  const nlohmann::json j = force_variants_json(stats.reduce([](std::vector<double>&) {}));
  auto mean = [&](const char* variant, const char* value) { return j[variant][value]["mean"].get<double>(); };
  // Total force: F_1 = (3,0,0), F_2 = (1.5,-2,0): ratio 2.5/3, cosine 4.5/7.5.
  EXPECT_NEAR(mean("total_force", "ratio"), 2.5 / 3.0, 1e-12);
  EXPECT_NEAR(mean("total_force", "cosine"), 0.6, 1e-12);
  EXPECT_NEAR(mean("total_force", "ratio_of_means"), 2.5 / 3.0, 1e-12);
  // Normal parts: 3 along x, 2 along -y: ratio 2/3, cosine 0.
  EXPECT_NEAR(mean("normal_force", "ratio"), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(mean("normal_force", "cosine"), 0.0, 1e-12);
  // Base contact out: (3,0,0) and the pull (0,0,-0.5): ratio 1/6, cosine 0.
  EXPECT_NEAR(mean("flowing_contacts", "ratio"), 0.5 / 3.0, 1e-12);
  // Tensile out: as the total force here; of the 3 flowing particles only 0 has two contacts.
  EXPECT_NEAR(mean("compressive_contacts", "ratio"), 2.5 / 3.0, 1e-12);
  EXPECT_NEAR(mean("compressive_contacts", "multi"), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(mean("total_force", "ratio_over_all"), 2.5 / 3.0 / 3.0, 1e-12);  // 1 of 3 particles
  EXPECT_NEAR(mean("total_force", "cosine_over_all"), 0.6 / 3.0, 1e-12);
  EXPECT_NEAR(j["total_force"]["ratio"]["err"].get<double>(), 0.0, 1e-12);
}

}  // namespace
}  // namespace bagnold::diagnostics
