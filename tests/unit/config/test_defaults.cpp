// SPDX-License-Identifier: MIT
// Keys left out take the defaults of DESIGN.md "Scene keys".
#include <gtest/gtest.h>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

TEST(ConfigDefaults, ChuteSceneWithOnlyTheDampingTakesEveryDefault) {
  const Scene s = parse_scene("[contact]\ne_n = 0.8\n", "minimal.toml");
  EXPECT_EQ(s.source, "minimal.toml");
  EXPECT_EQ(s.kind, SceneKind::chute);
  EXPECT_EQ(s.particles.count, 8000);
  EXPECT_EQ(s.box.base_x, 20.0);
  EXPECT_EQ(s.box.base_z, 10.0);
  EXPECT_EQ(s.contact.law, LawKind::linear);
  EXPECT_EQ(s.contact.k_n, 2e5);
  EXPECT_EQ(s.contact.e_n, 0.8);
  EXPECT_FALSE(s.contact.gamma_n);
  EXPECT_EQ(s.contact.kt_over_kn, 2.0 / 7.0);
  EXPECT_EQ(s.contact.gamma_t, 0.0);
  EXPECT_FALSE(s.contact.mu);
  EXPECT_EQ(s.chute.angle_deg, 24.0);
  EXPECT_EQ(s.chute.base_layers, 2);
  EXPECT_EQ(s.chute.initial_temperature, 0.0);
  EXPECT_EQ(s.run.dt_factor, 0.02);
  EXPECT_EQ(s.run.equilibrate_steps, 0);
  EXPECT_EQ(s.run.steps, 100000);
  EXPECT_EQ(s.run.sample_every, 100);
  EXPECT_EQ(s.run.thermo_every, 1000);
  EXPECT_EQ(s.run.seed, 1u);
  EXPECT_EQ(s.run.initial, "");
  EXPECT_EQ(s.run.wall_limit, "");
  EXPECT_EQ(s.neighbor.skin, 0.2);
  EXPECT_EQ(s.output.dir, "out");
  EXPECT_EQ(s.output.snapshot_every, 0);
  EXPECT_EQ(s.output.checkpoint_every, 0);
  EXPECT_EQ(s.diagnostics.bin_width, 1.0);
  EXPECT_EQ(s.diagnostics.bulk, (std::array<double, 2>{5.0, 35.0}));
  EXPECT_EQ(s.diagnostics.stop_at_rel_error, 0.0);
  EXPECT_EQ(s.parallel.partitioner, Partitioner::grid);
  EXPECT_EQ(s.parallel.grid, (std::array<std::int64_t, 2>{0, 0}));
  EXPECT_EQ(s.parallel.rebalance_threshold, 1.1);
  EXPECT_EQ(s.shear_box.phi, 0.5);
  EXPECT_EQ(s.shear_box.count, 500);
  EXPECT_EQ(s.shear_box.e_n, 0.8);
  EXPECT_EQ(s.shear_box.e_t, 1.0);
  EXPECT_EQ(s.shear_box.shear_rate, 1.0);
  EXPECT_EQ(s.shear_box.collisions_per_particle, 20000.0);
  EXPECT_EQ(s.shear_box.equilibrate_collisions_per_particle, 20000.0);
  EXPECT_EQ(s.shear_box.tc_duration, 0.0);
}

// DESIGN.md lists the keys of both kinds in one block: its [shear_box] table is a shear box's, the
// rest a chute's.
TEST(ConfigDefaults, TheSceneBlockOfDesignMdParsesAsPrinted) {
  const std::string block = R"(
[scene]
kind = "chute"
[particles]
count = 8000
[box]
base_x = 20.0
base_z = 10.0
[contact]
law = "linear"
k_n = 2e5
e_n = 0.8
kt_over_kn = 0.2857142857
gamma_t = 0.0
mu = 0.5
[chute]
angle_deg = 24.0
base_layers = 2
initial_temperature = 0.0
[run]
dt_factor = 0.02
equilibrate_steps = 0
steps = 100000
sample_every = 100
seed = 1
initial = ""
wall_limit = ""
[output]
dir = "out"
snapshot_every = 0
checkpoint_every = 0
[diagnostics]
bin_width = 1.0
bulk = [5.0, 35.0]
stop_at_rel_error = 0.0
[parallel]
partitioner = "grid"
grid = [0, 0]
rebalance_threshold = 1.1
[shear_box]
phi = 0.5
count = 500
e_n = 0.8
e_t = 1.0
shear_rate = 1.0
collisions_per_particle = 20000
)";
  const auto box_table = block.find("[shear_box]");
  const Scene s = parse_scene(block.substr(0, box_table), "design.toml");
  EXPECT_EQ(s.contact.mu, 0.5);
  EXPECT_EQ(s.contact.kt_over_kn, 0.2857142857);
  const Scene box = parse_scene("[scene]\nkind = \"shear_box\"\n" + block.substr(box_table), "design.toml");
  EXPECT_EQ(box.shear_box.collisions_per_particle, 20000.0);
}

TEST(ConfigDefaults, ShearBoxSceneNeedsNoContactDamping) {
  const Scene s = parse_scene("[scene]\nkind = \"shear_box\"\n", "box.toml");
  EXPECT_EQ(s.kind, SceneKind::shear_box);
  EXPECT_FALSE(s.contact.e_n);
  EXPECT_FALSE(s.contact.gamma_n);
  EXPECT_EQ(s.resolved.t_c, 0.0);  // no soft contact is resolved
  EXPECT_GT(s.resolved.side, 0.0);
}

TEST(ConfigDefaults, IntegersAreAcceptedWhereNumbersAreExpected) {
  const Scene s = parse_scene("[contact]\nk_n = 200000\ngamma_n = 90\n[chute]\nangle_deg = 22\n", "scene.toml");
  EXPECT_EQ(s.contact.k_n, 2e5);
  EXPECT_EQ(s.contact.gamma_n, 90.0);
  EXPECT_EQ(s.chute.angle_deg, 22.0);
}

TEST(ConfigDefaults, DottedKeysAndInlineTablesAreTheSameKeys) {
  const Scene s = parse_scene("contact.e_n = 0.7\nchute = { angle_deg = 23.0 }\n", "scene.toml");
  EXPECT_EQ(s.contact.e_n, 0.7);
  EXPECT_EQ(s.chute.angle_deg, 23.0);
}

}  // namespace
}  // namespace bagnold::config
