// SPDX-License-Identifier: MIT
// `--set key.path=value`: the value is read as TOML (else as a string) before validation.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "config_test_util.hpp"

namespace bagnold::config {
namespace {

using testing::scene_error;

const std::string base = "[contact]\ne_n = 0.8\n[chute]\nangle_deg = 24.0\n";

Scene with(const std::vector<std::string>& overrides) { return parse_scene(base, "scene.toml", overrides); }

TEST(ConfigOverrides, NumbersAreReadAsTomlAndTheSceneIsResolvedAgain) {
  const Scene s = with({"contact.k_n=2e6"});
  EXPECT_EQ(s.contact.k_n, 2e6);
  EXPECT_NEAR(s.resolved.t_c, 1.575e-3, 0.0005e-3);  // Table II, k_n = 2e6, e_n = 0.8
  EXPECT_EQ(with({"run.steps=5000"}).run.steps, 5000);
  EXPECT_EQ(with({"chute.angle_deg=22"}).chute.angle_deg, 22.0);
}

TEST(ConfigOverrides, StringsMayBeQuotedOrBare) {
  EXPECT_EQ(with({"contact.law=\"hertz\""}).contact.law, LawKind::hertz);
  EXPECT_EQ(with({"contact.law=hertz"}).contact.law, LawKind::hertz);
  EXPECT_EQ(with({"output.dir=runs/k2e6 a"}).output.dir, "runs/k2e6 a");
  EXPECT_EQ(with({"run.initial="}).run.initial, "");
  EXPECT_EQ(with({"run.wall_limit=23:50:00"}).run.wall_limit, "23:50:00");  // not a TOML time
  EXPECT_EQ(with({"run.wall_limit=100:00:00"}).run.wall_limit, "100:00:00");
}

TEST(ConfigOverrides, ArraysAndSpacesAroundTheKey) {
  const Scene s = with({"diagnostics.bulk=[4, 30.5]", " parallel.grid = [2, 1]"});
  EXPECT_EQ(s.diagnostics.bulk, (std::array<double, 2>{4.0, 30.5}));
  EXPECT_EQ(s.parallel.grid, (std::array<std::int64_t, 2>{2, 1}));
}

TEST(ConfigOverrides, KeysAndTablesAbsentFromTheFileCanBeSet) {
  const Scene s = with({"contact.mu=0.5", "neighbor.skin=0.3"});
  EXPECT_EQ(s.contact.mu, 0.5);
  EXPECT_EQ(s.neighbor.skin, 0.3);
  EXPECT_EQ(parse_scene("[scene]\nkind = \"shear_box\"\n", "box.toml", {"shear_box.phi=0.55"}).shear_box.phi, 0.55);
}

TEST(ConfigOverrides, TheLastOverrideOfAKeyWins) { EXPECT_EQ(with({"run.seed=3", "run.seed=4"}).run.seed, 4u); }

TEST(ConfigOverrides, ApplyBeforeValidationSoTheyCanRepairAFile) {
  const Scene s = parse_scene("[contact]\nk_n = -5\ne_n = 0.8\n", "scene.toml", {"contact.k_n=2e5"});
  EXPECT_EQ(s.contact.k_n, 2e5);
}

TEST(ConfigOverrides, DampingOverrideReplacesTheOtherDampingKeyOfTheFile) {
  const Scene by_gamma = with({"contact.gamma_n=89.62"});
  EXPECT_FALSE(by_gamma.contact.e_n);
  EXPECT_EQ(by_gamma.resolved.gamma_n, 89.62);
  const Scene by_e = parse_scene("[contact]\ngamma_n = 89.62\n", "scene.toml", {"contact.e_n=0.6"});
  EXPECT_FALSE(by_e.contact.gamma_n);
  EXPECT_NEAR(by_e.resolved.gamma_n, 203.01, 0.005);  // Table II, k_n = 2e5, e_n = 0.6
}

TEST(ConfigOverrides, BothDampingOverridesAreContradictory) {
  const std::string message = scene_error(base, {"contact.e_n=0.7", "contact.gamma_n=100"});
  EXPECT_NE(message.find("--set contact.gamma_n:"), std::string::npos) << message;
  EXPECT_NE(message.find("contact.e_n is at --set contact.e_n"), std::string::npos) << message;
}

TEST(ConfigOverrides, BadValueNamesTheOverrideInsteadOfAFileLine) {
  EXPECT_EQ(scene_error(base, {"contact.k_n=-5"}), "--set contact.k_n: expected a positive number, got -5");
  EXPECT_EQ(scene_error(base, {"run.steps=1.5"}), "--set run.steps: expected a non-negative integer, got 1.5");
  const std::string law = scene_error(base, {"contact.law=hertzian"});
  EXPECT_NE(law.find("--set contact.law: expected one of \"linear\", \"hertz\", got \"hertzian\""), std::string::npos)
      << law;
  EXPECT_NE(law.find("did you mean \"hertz\"?"), std::string::npos) << law;
}

TEST(ConfigOverrides, UnknownOrMalformedOverridesAreErrors) {
  EXPECT_EQ(scene_error(base, {"contact.kn=2e6"}), "--set contact.kn: unknown key (did you mean contact.k_n?)");
  EXPECT_EQ(scene_error(base, {"contact.k_n"}), "--set contact.k_n: expected key.path=value");
  EXPECT_EQ(scene_error(base, {"=3"}), "--set =3: expected key.path=value");
  EXPECT_NE(scene_error(base, {"resolved.dt=1e-5"}).find("--set resolved.dt: is computed"), std::string::npos);
  EXPECT_EQ(scene_error(base, {"contact=5"}),
            "--set contact: is a table; set one of its keys (--set contact.<key>=value)");
}

TEST(ConfigOverrides, AnOverrideIntoAValueOfTheFileNamesTheFileLine) {
  const std::string message = scene_error("contact = 5\n", {"contact.e_n=0.8"});
  EXPECT_EQ(message, "scene.toml:1: contact: expected a table [contact], got 5 (needed by --set contact.e_n)");
}

TEST(ConfigOverrides, LoadSceneAppliesOverridesToAFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("bagnold_config_override_" + std::to_string(::getpid()) + ".toml");  // one per process
  std::ofstream(path) << base;
  const Scene s = load_scene(path.string(), {"particles.count=1000"});
  std::filesystem::remove(path);
  EXPECT_EQ(s.particles.count, 1000);
  EXPECT_EQ(s.source, path.string());
}

}  // namespace
}  // namespace bagnold::config
