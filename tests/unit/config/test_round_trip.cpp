// SPDX-License-Identifier: MIT
// to_toml(): every key the scene's kind reads, readable again to the same scene; [resolved] is
// recomputed on input.
#include <gtest/gtest.h>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

using testing::expect_same_scene;
using testing::scene_error;

// A chute with every key it reads away from its default, but chute.initial_temperature: the
// velocities of a pour, which run.initial excludes (read back on its own below).
const std::string every_key = R"(
[scene]
kind = "chute"
[particles]
count = 12345
[box]
base_x = 17.5
base_z = 8.25
[contact]
law = "hertz"
k_n = 3.82e7
gamma_n = 1234.5678901234567
kt_over_kn = 0.3
gamma_t = 0.125
mu = 0.4
[chute]
angle_deg = 22.3
base_layers = 3
[run]
dt_factor = 0.015
equilibrate_steps = 2000000
steps = 3000000
sample_every = 50
thermo_every = 777
seed = 9007199254740993
initial = "steady/\"k2e5\"\\checkpoint.h5"
wall_limit = "23:50:00"
[neighbor]
skin = 0.35
[output]
dir = "runs/a b"
snapshot_every = 10000
checkpoint_every = 50000
[diagnostics]
bin_width = 0.5
bulk = [4.0, 30.0]
stop_at_rel_error = 0.01
[parallel]
partitioner = "metis"
grid = [3, 2]
rebalance_threshold = 1.25
)";

// A shear box with every key it reads away from its default.
const std::string every_box_key = R"(
[scene]
kind = "shear_box"
[run]
seed = 12
[output]
dir = "runs/box"
[shear_box]
phi = 0.55
count = 1000
e_n = 0.7
e_t = -0.5
shear_rate = 2.0
collisions_per_particle = 1000
equilibrate_collisions_per_particle = 500
tc_duration = 1e-4
)";

TEST(ConfigRoundTrip, EveryKeyAwayFromItsDefaultReadsBackUnchanged) {
  const Scene s = parse_scene(every_key, "every.toml");
  expect_same_scene(parse_scene(to_toml(s), "printed.toml"), s);
  EXPECT_EQ(s.run.seed, 9007199254740993u);  // above 2^53: kept exact as an integer
  const Scene poured = parse_scene("[contact]\ne_n = 0.7\n[chute]\ninitial_temperature = 0.75\n", "poured.toml");
  expect_same_scene(parse_scene(to_toml(poured), "printed.toml"), poured);
  EXPECT_EQ(poured.chute.initial_temperature, 0.75);
  const Scene box = parse_scene(every_box_key, "every_box.toml");
  expect_same_scene(parse_scene(to_toml(box), "printed.toml"), box);
  EXPECT_EQ(box.shear_box.tc_duration, 1e-4);
}

TEST(ConfigRoundTrip, DefaultsReadBackUnchanged) {
  const Scene chute = parse_scene("[contact]\ne_n = 0.7\n", "chute.toml");
  expect_same_scene(parse_scene(to_toml(chute), "printed.toml"), chute);
  const Scene box = parse_scene("[scene]\nkind = \"shear_box\"\n", "box.toml");
  expect_same_scene(parse_scene(to_toml(box), "printed.toml"), box);
}

using Contract = std::vector<std::pair<std::string, std::vector<std::string>>>;

// Every table of the contract in text holds its keys, and text has no other table.
void expect_tables(const std::string& text, const Contract& contract) {
  std::size_t tables = 0;
  for (std::size_t at = text.find("\n["); at != std::string::npos; at = text.find("\n[", at + 1)) ++tables;
  EXPECT_EQ(tables, contract.size()) << text;
  for (const auto& [section, keys] : contract) {
    const auto at = text.find("\n[" + section + "]\n");
    ASSERT_NE(at, std::string::npos) << section;
    const auto end = text.find("\n[", at + 1);
    const std::string body = text.substr(at, end - at);
    std::size_t lines = 0;
    for (std::size_t nl = body.find("\n", 1); nl != std::string::npos; nl = body.find("\n", nl + 1)) {
      lines += nl + 1 < body.size() && body[nl + 1] != '#' && body[nl + 1] != '\n';
    }
    EXPECT_EQ(lines, keys.size()) << body;
    for (const auto& key : keys) EXPECT_NE(body.find("\n" + key + " = "), std::string::npos) << section << "." << key;
  }
}

TEST(ConfigRoundTrip, AChutePrintsEveryKeyOfTheContractItReadsAndItsResolvedTable) {
  const std::string text = to_toml(parse_scene("[contact]\ne_n = 0.8\nmu = 0.5\n", "scene.toml"));
  expect_tables(text, {
      {"scene", {"kind"}},
      {"particles", {"count"}},
      {"box", {"base_x", "base_z"}},
      {"contact", {"law", "k_n", "e_n", "kt_over_kn", "gamma_t", "mu"}},
      {"chute", {"angle_deg", "base_layers", "initial_temperature"}},
      {"run",
       {"dt_factor", "equilibrate_steps", "steps", "sample_every", "thermo_every", "seed", "initial", "wall_limit"}},
      {"neighbor", {"skin"}},
      {"output", {"dir", "snapshot_every", "checkpoint_every", "size_warning_gb"}},
      {"diagnostics", {"bin_width", "bulk", "stop_at_rel_error"}},
      {"parallel", {"partitioner", "grid", "rebalance_threshold"}},
      {"resolved", {"t_c", "dt", "e_n", "gamma_n", "k_t"}},
  });
  EXPECT_NE(text.find("# gamma_n not given"), std::string::npos);
}

TEST(ConfigRoundTrip, AShearBoxPrintsOnlyTheKeysItReadsAndTheBoxItResolves) {
  const std::string text = to_toml(parse_scene("[scene]\nkind = \"shear_box\"\n", "scene.toml"));
  expect_tables(text, {
      {"scene", {"kind"}},
      {"run", {"seed", "wall_limit"}},
      {"output", {"dir", "checkpoint_every"}},
      {"shear_box",
       {"phi", "count", "e_n", "e_t", "shear_rate", "collisions_per_particle", "equilibrate_collisions_per_particle",
        "tc_duration", "start"}},
      {"resolved", {"side", "image_speed", "equilibrate_collisions", "collisions"}},
  });
  // No chute quantity: contact time, time step, damping, tangential stiffness.
  for (const std::string chute : {"t_c", "dt", "gamma_n", "k_t", "k_n", "dt_factor"}) {
    std::string line = "\n";  // built up: GCC 12 warns falsely (-Wrestrict) on "\n" + chute
    line += chute;
    line += " = ";
    EXPECT_EQ(text.find(line), std::string::npos) << chute;
  }
}

TEST(ConfigRoundTrip, AShearBoxResolvesItsBox) {
  const Scene box = parse_scene("[scene]\nkind = \"shear_box\"\n[shear_box]\ncount = 500\nphi = 0.5\n"
                                "shear_rate = 2.0\ncollisions_per_particle = 20000\n"
                                "equilibrate_collisions_per_particle = 1000.5\n",
                                "box.toml");
  // L^3 = N pi / (6 phi) = 523.599 d^3: L = 8.0600 d (Sec. II: N spheres at volume fraction phi).
  EXPECT_NEAR(box.resolved.side, 8.0600, 0.00005);
  EXPECT_NEAR(box.resolved.image_speed, 16.1200, 0.0001);
  EXPECT_EQ(box.resolved.collisions, 10000000);
  EXPECT_EQ(box.resolved.equilibrate_collisions, 500250);
  EXPECT_EQ(box.resolved.t_c, 0.0);  // nothing of the chute is resolved
  EXPECT_EQ(box.resolved.dt, 0.0);
}

TEST(ConfigRoundTrip, ResolvedTableIsAcceptedButRecomputed) {
  const Scene s = parse_scene("[contact]\ne_n = 0.8\n", "scene.toml");
  const Scene edited = parse_scene("[contact]\ne_n = 0.8\n[resolved]\ndt = 1.0\nt_c = 2\n", "scene.toml");
  EXPECT_EQ(edited.resolved.dt, s.resolved.dt);
  EXPECT_EQ(edited.resolved.t_c, s.resolved.t_c);
  const Scene changed = parse_scene(to_toml(s), "printed.toml", {"contact.k_n=2e6"});
  EXPECT_NEAR(changed.resolved.t_c, 1.575e-3, 0.0005e-3);  // Table II: from the keys, not the printed table
}

TEST(ConfigRoundTrip, ResolvedTableHoldsOnlyItsOwnNumbers) {
  EXPECT_EQ(scene_error("[contact]\ne_n = 0.8\n[resolved]\nk_n = 1.0\n"),
            "scene.toml:4: resolved.k_n: unknown key ([resolved] of a chute scene holds only t_c, dt, e_n, gamma_n, "
            "k_t)");
  EXPECT_EQ(scene_error("[contact]\ne_n = 0.8\n[resolved]\ndt = \"small\"\n"),
            "scene.toml:4: resolved.dt: expected a number, got \"small\"");
}

}  // namespace
}  // namespace bagnold::config
